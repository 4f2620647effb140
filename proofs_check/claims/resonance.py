"""Claims of Section 4 from Example ex:resonance on: unbounded solutions under resonance, the remarks after it."""

from proofs_check.checks.certified.resonance import check_res_alpha_certified
from proofs_check.checks.numeric.resonance import (
    check_nonresonant,
    check_resonance_bound,
    check_unbounded_minus,
    check_unbounded_plus,
)
from proofs_check.checks.symbolic.resonance import (
    check_displacement,
    check_example2,
    check_res_alpha,
    check_res_bound,
    check_res_green,
    check_res_integral,
    check_res_osc,
    check_res_th,
)
from proofs_check.claims.registry import Claim, certified, numeric, symbolic
from proofs_check.results import Kind

SECTION = "4. A Massera-type Theorem"
_BASE = ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5")

CLAIMS: tuple[Claim, ...] = (
    Claim(
        id="ex:resonance", kind=Kind.EXAMPLE, section=SECTION, title="Resonance: unbounded shape and velocity",
        printed=(r"$n=2$, $m_1=m_2=1$, $\Ash= k$, $L_1(t)=A\cos(\sqrt{2k} t)$, $F_i$ satisfying (A1), (A2), (A3), "
                 r"(A4$^*$) and \eqref{eq:bound}: all solutions have unbounded shape (\eqref{eq:unboundedplus}, "
                 r"\eqref{eq:unboundedminus}) and unbounded velocity."),
        uses=("eq:bound", "eq:example2", "eq:res_osc", "stmt:res-green", "stmt:res-integral", "stmt:res-th"),
        checks=(symbolic(check_res_th), numeric(check_unbounded_plus), numeric(check_unbounded_minus),),
    ),
    Claim(
        id="eq:bound", kind=Kind.HYPOTHESIS, section=SECTION, title="Bounded friction",
        printed=r"\abs{F_1(t,v_1)}+\abs{F_2(t,v_2)}\leq\alpha \in (0, kA),\quad (t,v_1,v_2)\in\R\times \R\times\R",
        checks=(symbolic(check_res_alpha),),
    ),
    Claim(
        id="eq:example2", kind=Kind.EQUATION, section=SECTION, title="The resonant system",
        printed=(r"\ddot{x}_1=-F_1(t,\dot{x}_1)+k(x_2-x_1)-kA\cos (\sqrt{2k}t),\quad \ddot{x}_2=-F_2(t,\dot{x}_2)+"
                 r"k(x_1-x_2)+kA\cos(\sqrt{2k} t)"),
        uses=("eqcrawl", "eq:Aenergy"),
        checks=(symbolic(check_example2),),
    ),
    Claim(
        id="eq:res_osc", kind=Kind.EQUATION, section=SECTION, title="The forced oscillator of the shape",
        printed=r"\ddot{w}+2kw=p(t)+2kA\cos(\sqrt{2k} t),\qquad p(t)\coloneqq -F_2(t,\dot{x}_2(t))+F_1(t,\dot{x}_1(t))",
        uses=("eq:example2",),
        checks=(symbolic(check_res_osc),),
    ),
    Claim(
        id="eq:unboundedplus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded above",
        printed=r"\limsup_{t\to +\infty} w(t)=+\infty", uses=("stmt:res-th",),
        checks=(symbolic(check_res_th), numeric(check_unbounded_plus),),
    ),
    Claim(
        id="eq:unboundedminus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded below",
        printed=r"\liminf_{t\to +\infty}  w(t)=-\infty", uses=("stmt:res-th",),
        checks=(symbolic(check_res_th), numeric(check_unbounded_minus),),
    ),
    Claim(
        id="stmt:res-green", kind=Kind.STATEMENT, section=SECTION, title="Variation of constants for eq:res_osc",
        printed=(r"w(t)=w_h(t)+\int_0^t \sin(\sqrt{2k}(t-s))[p(s)+2kA\cos(\sqrt{2k} s)]\,ds,\quad w_h(t)=C_1"
                 r"\cos(\sqrt{2k} t)+C_2\sin(\sqrt{2k} t)"),
        uses=("eq:res_osc",),
        checks=(symbolic(check_res_green),),
    ),
    Claim(
        id="stmt:res-integral", kind=Kind.STATEMENT, section=SECTION, title="The resonant integral and the two-sided bound",
        printed=(r"\int_0^t \sin(\sqrt{2k}(t-s))\cos(\sqrt{2k} t)\,ds=\frac{t}{2}\sin(\sqrt{2k} t);\quad"
                 r"(-\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)\leq w(t)\leq (\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)"),
        uses=("stmt:res-green", "eq:bound"),
        checks=(symbolic(check_res_integral), symbolic(check_res_bound), numeric(check_resonance_bound),),
    ),
    Claim(
        id="stmt:res-th", kind=Kind.STATEMENT, section=SECTION, title="The sequences t_h and tau_h",
        printed=(r"t_h\coloneqq \frac{1}{\sqrt{2k}}(2h+1/2)\pi:\ \lim_{h\to +\infty}w(t_h)=+\infty;\quad "
                 r"\tau_h\coloneqq t_h+\frac{\pi}{\sqrt{2k}}:\ \lim_{h\to+\infty} w(\tau_h)=-\infty"),
        uses=("stmt:res-integral",),
        checks=(symbolic(check_res_th),),
    ),
    Claim(
        id="stmt:res-alpha", kind=Kind.STATEMENT, section=SECTION, title="The bound alpha of the simulated law",
        printed=(r"k=2,\ A=3,\ F_1=F_2=\tfrac{1}{4}\arctan(v)(5-\arctan(v)):\quad \alpha=\frac{5}{4}\pi+"
                 r"\frac{\pi^2}{8}\in (0,6)"),
        uses=("eq:bound",),
        checks=(symbolic(check_res_alpha), certified(check_res_alpha_certified),),
    ),
    Claim(
        id="stmt:nonresonant", kind=Kind.REMARK, section=SECTION, title="Off resonance a periodic attractor seems to exist",
        printed=(r"If we eliminate the resonance \dots considering for example $L_1(t)=\cos(t)$, the numerical "
                 r"simulations \dots suggest the possible existence of a global periodic attractor."),
        uses=("ex:resonance",),
        checks=(numeric(check_nonresonant),),
    ),
    Claim(
        id="rem:displacement", kind=Kind.REMARK, section=SECTION, title="Positions as displacements",
        printed=(r"Any choice of the reference configuration $\xi$ leads to the very same dynamics \eqref{eqcrawl}, "
                 r"up to embedding the constant $\xi_{i+1}-\xi_i$ in $L_i(t)$."),
        uses=("eqcrawl", "eq:Aenergy"),
        checks=(symbolic(check_displacement),),
    ),
)
