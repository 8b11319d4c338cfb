//! The problem type shared by every collection.

/// Which kinds of constraint a problem has, besides bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ProblemKind {
    /// Only equality constraints (bounds allowed).
    Equality,
    /// Only inequality constraints (bounds allowed).
    Inequality,
    /// Both equality and inequality constraints.
    Mixed,
    /// No general constraints: bounds only.
    BoundOnly,
}

impl ProblemKind {
    /// The kind implied by the numbers of equality and inequality constraints.
    pub fn from_counts(num_eq: usize, num_ineq: usize) -> Self {
        match (num_eq > 0, num_ineq > 0) {
            (true, true) => Self::Mixed,
            (true, false) => Self::Equality,
            (false, true) => Self::Inequality,
            (false, false) => Self::BoundOnly,
        }
    }

    /// A short lower-case name: `equality`, `inequality`, `mixed` or `bound-only`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Equality => "equality",
            Self::Inequality => "inequality",
            Self::Mixed => "mixed",
            Self::BoundOnly => "bound-only",
        }
    }
}

/// One test problem.
#[derive(Clone, Debug)]
pub struct HsProblem {
    /// The problem's number in the Hock-Schittkowski collection (e.g. 71 for HS71); 1000 and
    /// above for the infeasible set, 2000 and above for the hard-linearisation set.
    pub number: u32,
    /// A short name (`"HS71"`, or a descriptive name for the extra sets).
    pub name: &'static str,
    /// Which kinds of constraint the problem has.
    pub kind: ProblemKind,
    /// Number of variables `n`.
    pub n: usize,
    /// Number of equality constraints (they come first in the constraint vector).
    pub num_eq: usize,
    /// Number of inequality constraints `c_i(x) >= 0` (after the equalities).
    pub num_ineq: usize,
    /// Lower bounds (`f64::NEG_INFINITY` where there is none), length `n`.
    pub lower: Vec<f64>,
    /// Upper bounds (`f64::INFINITY` where there is none), length `n`.
    pub upper: Vec<f64>,
    /// The standard starting point, length `n`.
    pub x0: Vec<f64>,
    /// Whether `x0` satisfies all constraints and bounds as published (checked by the tests).
    pub x0_feasible: bool,
    /// The optimal objective value: the published one, or the recomputed one where the notes say
    /// so; NaN for an infeasible problem.
    pub f_star: f64,
    /// The optimal point (for an infeasible problem: the least-violation point), where known.
    pub x_star: Option<Vec<f64>>,
    /// Objective `f(x)`.
    pub objective: fn(&[f64]) -> f64,
    /// Gradient of the objective, written into a slice of length `n`.
    pub gradient: fn(&[f64], &mut [f64]),
    /// All constraints (equalities, then inequalities), written into a slice of length
    /// `num_eq + num_ineq`.
    pub constraints: fn(&[f64], &mut [f64]),
    /// Dense row-major Jacobian of all constraints, written into a slice of length
    /// `(num_eq + num_ineq) * n`.
    pub constraint_jacobian: fn(&[f64], &mut [f64]),
    /// Where `x0`, `f_star` and `x_star` come from, and every discrepancy found against the
    /// published values.
    pub notes: &'static str,
}

impl HsProblem {
    /// Number of constraints `m = num_eq + num_ineq`.
    pub fn num_constraints(&self) -> usize {
        self.num_eq + self.num_ineq
    }

    /// The constraint values at `x` as a new vector of length `m`.
    pub fn constraint_values(&self, x: &[f64]) -> Vec<f64> {
        let mut c = vec![0.0; self.num_constraints()];
        (self.constraints)(x, &mut c);
        c
    }

    /// The largest violation at `x` of the equalities (`|c_i|`), the inequalities
    /// (`max(0, -c_i)`) and the bounds (`max(0, lower - x, x - upper)`); 0 when `x` is feasible.
    pub fn violation(&self, x: &[f64]) -> f64 {
        let c = self.constraint_values(x);
        let eq = c[..self.num_eq].iter().map(|v| v.abs());
        let ineq = c[self.num_eq..].iter().map(|v| (-v).max(0.0));
        let bounds = x
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(xi, (lo, up))| (lo - xi).max(xi - up).max(0.0));
        eq.chain(ineq).chain(bounds).fold(0.0, f64::max)
    }
}
