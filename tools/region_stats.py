"""Region means of two renderers compared with honest standard errors.

Each renderer is run with K independent seeds. A region's mean in one run is
one sample; the K samples give the mean m and its standard error
se = s/√K (s the sample standard deviation). This holds for quasi-random
renderers too, whose pixels are correlated within one image: only the runs
need be independent. Then

    z = (m_P − m_M) / √(se_P² + se_M²),

which follows Student's t with the Welch-Satterthwaite degrees of freedom
ν = (se_P² + se_M²)² / (se_P⁴/(K_P−1) + se_M⁴/(K_M−1)) when both means agree.
With N tests at overall level α (Bonferroni), a test fails when
|z| > t*, the two-sided α/N quantile of t with the smallest ν of all tests
(one threshold, and conservative).
"""

import math
from dataclasses import dataclass

import numpy as np


def _betacf(a, b, x):
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 400):
        for num in (m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                    -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc(a, b, x):
    """The regularised incomplete beta function I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbeta = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(lbeta) * _betacf(a, b, x) / a
    return 1.0 - math.exp(lbeta) * _betacf(b, a, 1.0 - x) / b


def t_two_sided_p(t, nu):
    """P(|T| > |t|) for Student's t with ν degrees of freedom."""
    return betainc(0.5 * nu, 0.5, nu / (nu + t * t))


def t_threshold(p, nu):
    """The t with P(|T| > t) = p (bisection on the monotone tail)."""
    lo, hi = 0.0, 1.0
    while t_two_sided_p(hi, nu) > p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_two_sided_p(mid, nu) > p else (lo, mid)
    return 0.5 * (lo + hi)


def grid_regions(width, height, n, exclude):
    """The whole image and an n × n grid of blocks over it, each without
    the pixels in `exclude` (a boolean (height, width) mask); blocks of
    fewer than 16 pixels are dropped. The whole image is the region where a
    uniform bias shows best."""
    regions = [("all", ~exclude)]
    ys = np.linspace(0, height, n + 1).round().astype(int)
    xs = np.linspace(0, width, n + 1).round().astype(int)
    for by in range(n):
        for bx in range(n):
            m = np.zeros((height, width), bool)
            m[ys[by]:ys[by + 1], xs[bx]:xs[bx + 1]] = True
            m &= ~exclude
            if m.sum() >= 16:
                regions.append((f"r{by}c{bx}", m))
    return regions


def region_means(images, regions):
    """(K, R, C): the mean of each channel over each region in each run."""
    images = np.asarray(images, dtype=float)  # (K, H, W, C)
    return np.stack([np.stack([img[m].mean(0) for _, m in regions]) for img in images])


@dataclass
class Row:
    region: str
    channel: str
    p_mean: float
    m_mean: float
    rel: float  # (P − M) / M
    z: float
    nu: float
    z_half_percent: float  # the |z| a bias of 0.5 % of M would give
    se_p: float  # the standard errors, relative to M
    se_m: float


def compare(p_means, m_means, regions, channels):
    kp, km = len(p_means), len(m_means)
    mp, mm = p_means.mean(0), m_means.mean(0)
    vp = p_means.var(0, ddof=1) / kp
    vm = m_means.var(0, ddof=1) / km
    rows = []
    for r, (name, _) in enumerate(regions):
        for c, ch in enumerate(channels):
            v = vp[r, c] + vm[r, c]
            se = math.sqrt(v)
            den = vp[r, c] ** 2 / (kp - 1) + vm[r, c] ** 2 / (km - 1)
            nu = v * v / den if den > 0 else float(kp + km - 2)
            rows.append(Row(name, ch, mp[r, c], mm[r, c], (mp[r, c] - mm[r, c]) / mm[r, c],
                            (mp[r, c] - mm[r, c]) / se if se > 0 else 0.0, nu,
                            0.005 * abs(mm[r, c]) / se if se > 0 else math.inf,
                            math.sqrt(vp[r, c]) / abs(mm[r, c]), math.sqrt(vm[r, c]) / abs(mm[r, c])))
    return rows


def bonferroni_threshold(rows, alpha):
    """The |z| beyond which a test fails: Student t at the smallest Welch ν
    of all rows, two-sided, at α / (number of rows)."""
    nu = min(r.nu for r in rows)
    return t_threshold(alpha / len(rows), nu), nu
