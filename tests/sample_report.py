"""A fixed, realistic :class:`Report` for the renderer tests and golden files.

Built from hand-made results (no check runs), covering every status and method, with formulas from
``sympy.latex`` of real expressions, the paper's own LaTeX quotes (``\\eqref``, ``\\norm``, ``\\Ash``,
``\\coloneqq``, ``$`` inside ``\\text``), prose fields with LaTeX special characters and non-ASCII text.
"""

from __future__ import annotations

import sympy as sp

from proofs_check.paper.findings import summarize
from proofs_check.results import CheckResult, ClaimResult, Kind, Method, Status, combine
from verify.report import FigureRef, Report

t, v, mu, k, x = sp.symbols("t v mu k x", real=True)
_z = sp.Symbol("z", real=True)


def _claim(id: str, kind: Kind, section: str, title: str, printed: str, checks: tuple[CheckResult, ...],
           uses: tuple[str, ...] = ()) -> ClaimResult:
    c = combine(checks)
    status, reason, corrected = c.status, c.reason, c.corrected
    return ClaimResult(id=id, kind=kind, section=section, title=title, printed=printed, checks=checks,
                       status=status, reason=reason, corrected=corrected, uses=uses)


def sample_report() -> Report:
    """The sample report (same value on every call)."""
    s2 = "2. A model of rectilinear crawling locomotion"
    s4 = "4. A Massera-type theorem"
    energy_lhs = sp.Rational(1, 2) * sp.Symbol(r"\dot{E}")
    law = mu * sp.atan(v) * (5 - sp.atan(v)) / 4
    mass = _claim(
        "eq:massmatrix", Kind.DEFINITION, s2, "The inertia matrix",
        r"\mathbb{M}=\diag(m_1,m_2,\cdots, m_n),\quad \,m_i>0",
        (CheckResult(name="check_mass_matrix", method=Method.SYMBOLIC, status=Status.HOLDS,
                     scope="n = 2..12", evidence="M = diag(m) is symmetric positive definite for m_i > 0",
                     printed=sp.latex(sp.diag(sp.Symbol("m_1"), sp.Symbol("m_2")))),),
    )
    aenergy = _claim(
        "eq:Aenergy", Kind.EQUATION, s2, "Gradient of the elastic energy",
        r"\nabla_x\EE(t,x)=\A x -\ell(t) \qquad\text{where\, $\ell(t)= P^\top\Ash L(t)$}",
        (CheckResult(name="check_gradient", method=Method.SYMBOLIC, status=Status.HOLDS, scope="general n",
                     evidence="simplify(grad E - (A x - l)) == 0 for n = 2..12 and by the index argument",
                     printed=sp.latex(sp.Eq(sp.Derivative(sp.Function("E")(x), x), k * x - sp.cos(2 * sp.pi * t)))),
         CheckResult(name="check_gradient_numeric", method=Method.NUMERIC, status=Status.HOLDS,
                     scope="200 random (t, x), n = 50", evidence="max |grad E - (A x - l)| = 3.6e-15",
                     tolerance="atol = 1e-12: 100 x the rounding of the O(n) sums; a wrong sign is O(1)",
                     details={"max_error": 3.552713678800501e-15, "samples": 200})),
        uses=("hyp:A5",),
    )
    dote = _claim(
        "eq:dotE", Kind.EQUATION, s4, "Derivative of E along two solutions",
        r"\dot E=-\langle F(t,v)-F(t, w), v- w\rangle\leq -\hat \mu\norm{v- w}^2\leq -\hat \mu C_{\mathbb{M}}\norm{v-w}^2_{\mathbb{M}}",
        (CheckResult(name="check_dotE_constant", method=Method.SYMBOLIC, status=Status.MISPRINT,
                     scope="general n", evidence="the constant is 1/max m_i, not C_M = min m_i: fails for m = (1, 3)",
                     printed=sp.latex(sp.Le(energy_lhs, -mu * sp.Symbol("C_M") * _z**2)),
                     corrected=sp.latex(sp.Le(energy_lhs, -mu / sp.Max(sp.Symbol("m_1"), sp.Symbol("m_2")) * _z**2)),
                     consequences="th:contrazione uses it; the rate 2 mu / max m_i still gives the contraction, "
                                  "so th:contrazione survives with that rate"),),
        uses=("eq:E",),
    )
    contraction = _claim(
        "th:contrazione", Kind.THEOREM, s4, "Contraction of the reduced dynamics",
        (r"Assume (A1)--(A5). Let $(z,v)$ and $(\zeta,w)$ be two solutions of \eqref{eq:reduced} with $v$ "
         r"bounded. Then $\norm{z-\zeta}_{\Ash}\to 0$ and $\norm{v-w}\to0$ as $t\to+\infty$ (see \cite[Section 1.5]{Hale80})."),
        (CheckResult(name="check_contraction_gap", method=Method.PROPERTY, status=Status.GAP,
                     scope="400 drawn models, n = 2..6 (seed 20261213)",
                     evidence="the step from (4.7) to (4.8) needs v - w bounded, which the statement does not assume",
                     tolerance="E(t) compared with rtol = 1e-8 (integrator rtol 1e-10, 100-fold margin)",
                     consequences="cor:contrazione_lip inherits the hypothesis"),
         CheckResult(name="check_contraction_numeric", method=Method.NUMERIC, status=Status.HOLDS,
                     scope="paper:ex-linear, 3 initial conditions", evidence="E(t) decays like exp(-0.38 t), R^2 = 0.9999",
                     tolerance="fit on t in [5, 40]; slope known to 2 % (100 % = 0.38)",
                     printed=sp.latex(sp.Le(sp.Function("E")(t), sp.Symbol("E_0") * sp.exp(-mu * t))))),
        uses=("eq:dotE", "eq:E"),
    )
    resonance = _claim(
        "ex:resonance", Kind.EXAMPLE, s4, "An unbounded reduced dynamics (resonance)",
        r"\ddot{w}+2kw=p(t)+2kA\cos(\sqrt{2k} t),\qquad p(t)\coloneqq -F_2(t,\dot{x}_2(t))+F_1(t,\dot{x}_1(t))",
        (CheckResult(name="check_resonance_bound", method=Method.CERTIFIED, status=Status.FAILS,
                     scope="k = 2, A = 3, F = atan(v)(5 - atan v)/4",
                     evidence="sup |F_1| + |F_2| = 5.43 > kA = 6 is false: alpha = 5pi/4 + ... exceeds the bound #1 & 50% ~ 10^3",
                     printed=sp.latex(law), tolerance="ball arithmetic, radius < 1e-30"),),
        uses=("eq:bound",),
    )
    open_claim = _claim(
        "stmt:nonresonant", Kind.STATEMENT, s4, "Bounded solutions without resonance",
        r"If we eliminate the resonance \dots considering for example $L_1(t)=\cos(t)$, the numerical simulations suggest convergence",
        (CheckResult(name="check_nonresonant", method=Method.NUMERIC, status=Status.UNDETERMINED,
                     scope="t in [0, 2000]", evidence="no cycle found within 2000 periods (Newton did not converge); µ ≤ 0.1",
                     tolerance="shooting residual 1e-9"),),
    )
    unchecked = _claim("stmt:psi-bound", Kind.STATEMENT, s4, "A bound on psi", r"\psi\leq\frac{1}{2}\Psi", ())
    prose_claim = _claim(
        "hyp:A1", Kind.HYPOTHESIS, s2, "(A1) Carathéodory and periodic",
        r"$F\colon \R\times \R^n\to\R^n$ is a Carathéodory function and is $T$-periodic in $t$",
        (CheckResult(name="check_A1", method=Method.SYMBOLIC, status=Status.HOLDS, scope="every built-in model",
                     evidence="F is continuous and T-periodic: simplify(F(t + T, v) - F(t, v)) == 0",
                     printed="F is continuous and T-periodic in t for every model"),),
    )
    figures = (
        FigureRef(label="fig:linear", stem="figures/fig-linear", title="Example ex:linear",
                  caption="Shape $z(t)$ and barycentre velocity of three solutions (orange solid, violet dash-dotted, green dashed)."),
        FigureRef(label="fig:convergence", stem="figures/fig-convergence", title="Convergence",
                  caption="E(t) between pairs of solutions, semilog scale; the dashed line is the bound of eq:dotE.",
                  animation="figures/gait.gif"),
    )
    metadata = {
        "command": "verify report --out reports --seed 20261213",
        "platform": "Linux-x86_64 / CPython 3.11",
        "seeds": {"hypothesis": 20261213},
        "tolerances": {"integrator_rtol": 1e-10, "integrator_atol": 1e-12},
        "versions": {"massera-check": "0.1.0", "numpy": "2.4.0", "sympy": "1.14.0"},
    }
    results = (mass, prose_claim, aenergy, dote, contraction, resonance, open_claim, unchecked)
    return Report(title="massera-check: Gidoni & Margheri, a Massera-type theorem", results=results,
                  figures=figures, metadata=metadata, findings=summarize(results),
                  blueprint=FigureRef(label="blueprint", stem="figures/blueprint", title="Blueprint of the claims",
                                      caption="Each claim and what it uses; colour by verdict."))
