"""Published data of Turnip & Hong used for comparisons (not computed here)."""

from __future__ import annotations

from typing import Dict, List, Tuple

#: Table 4 of the paper: optimal (c1, c2) [Ns/m] per road and band (0-4, 4-8, 8-12, 12+ Hz).
#: The paper states neither the speed nor the force limits behind it (spec, sections 5-7).
TABLE4: Dict[str, List[Tuple[float, float]]] = {
    "asphalt": [(3544.7, 4000.0), (1544.7, 4000.0), (4000.0, 1180.9), (873.95, 4000.0)],
    "concrete": [(3573.9, 4000.0), (1689.8, 3782.7), (3913.2, 3313.8), (1558.6, 3891.0)],
    "rough": [(3596.1, 4000.0), (1506.2, 1819.0), (2356.8, 0.0), (317.65, 2561.0)],
}
