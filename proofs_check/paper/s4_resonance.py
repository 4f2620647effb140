"""The claims of Section 4 from Example ex:resonance on: unbounded solutions under resonance, the remarks after it.

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "4. A Massera-type Theorem"

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="ex:resonance", kind=Kind.EXAMPLE, section=SECTION, title="Resonance: unbounded shape and velocity",
        printed=(r"$n=2$, $m_1=m_2=1$, $\Ash= k$, $L_1(t)=A\cos(\sqrt{2k} t)$, $F_i$ satisfying (A1), (A2), (A3), "
                 r"(A4$^*$) and \eqref{eq:bound}: all solutions have unbounded shape (\eqref{eq:unboundedplus}, "
                 r"\eqref{eq:unboundedminus}) and unbounded velocity."),
        uses=("eq:bound", "eq:example2", "eq:res_osc", "stmt:res-green", "stmt:res-integral", "stmt:res-th"),
    ),
    Statement(
        id="eq:bound", kind=Kind.HYPOTHESIS, section=SECTION, title="Bounded friction",
        printed=r"\abs{F_1(t,v_1)}+\abs{F_2(t,v_2)}\leq\alpha \in (0, kA),\quad (t,v_1,v_2)\in\R\times \R\times\R",
    ),
    Statement(
        id="eq:example2", kind=Kind.EQUATION, section=SECTION, title="The resonant system",
        printed=(r"\ddot{x}_1=-F_1(t,\dot{x}_1)+k(x_2-x_1)-kA\cos (\sqrt{2k}t),\quad \ddot{x}_2=-F_2(t,\dot{x}_2)+"
                 r"k(x_1-x_2)+kA\cos(\sqrt{2k} t)"),
        uses=("eqcrawl", "eq:Aenergy"),
        # the right-hand sides x_1'', x_2'' (F_i stands for F_i(t, x_i'))
        parts=(Part("rhs_1", "-F1 + k*(x2 - x1) - k*A*cos(sqrt(2*k)*t)", ("F1", "F2", "k", "x1", "x2", "A", "t"), line=537),
               Part("rhs_2", "-F2 + k*(x1 - x2) + k*A*cos(sqrt(2*k)*t)", ("F1", "F2", "k", "x1", "x2", "A", "t"), line=538)),
    ),
    Statement(
        id="eq:res_osc", kind=Kind.EQUATION, section=SECTION, title="The forced oscillator of the shape",
        printed=r"\ddot{w}+2kw=p(t)+2kA\cos(\sqrt{2k} t),\qquad p(t)\coloneqq -F_2(t,\dot{x}_2(t))+F_1(t,\dot{x}_1(t))",
        uses=("eq:example2",),
        # w'' + stiffness w = forcing for the shape w = x_2 - x_1, with p = p_def
        parts=(Part("stiffness", "2*k", ("k",), line=548),
               Part("forcing", "p + 2*k*A*cos(sqrt(2*k)*t)", ("p", "k", "A", "t"), line=548),
               Part("p_def", "-F2 + F1", ("F1", "F2"), line=544)),
    ),
    Statement(
        id="eq:unboundedplus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded above",
        printed=r"\limsup_{t\to +\infty} w(t)=+\infty",
        uses=("stmt:res-th",),
    ),
    Statement(
        id="eq:unboundedminus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded below",
        printed=r"\liminf_{t\to +\infty}  w(t)=-\infty",
        uses=("stmt:res-th",),
    ),
    Statement(
        id="stmt:res-green", kind=Kind.STATEMENT, section=SECTION, title="Variation of constants for eq:res_osc",
        printed=(r"w(t)=w_h(t)+\int_0^t \sin(\sqrt{2k}(t-s))[p(s)+2kA\cos(\sqrt{2k} s)]\,ds,\quad w_h(t)=C_1"
                 r"\cos(\sqrt{2k} t)+C_2\sin(\sqrt{2k} t)"),
        uses=("eq:res_osc",),
        # the kernel K(t, s) of w = w_h + int_0^t K(t, s) g(s) ds, g = p + 2kA cos(sqrt(2k) s)
        parts=(Part("kernel", "sin(sqrt(2*k)*(t - s))", ("k", "t", "s"), line=560,
                    corrected="sin(sqrt(2*k)*(t - s))/sqrt(2*k)"),),
    ),
    Statement(
        id="stmt:res-integral", kind=Kind.STATEMENT, section=SECTION, title="The resonant integral and the two-sided bound",
        printed=(r"\int_0^t \sin(\sqrt{2k}(t-s))\cos(\sqrt{2k} t)\,ds=\frac{t}{2}\sin(\sqrt{2k} t);\quad"
                 r"(-\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)\leq w(t)\leq (\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)"),
        uses=("stmt:res-green", "eq:bound"),
        # int_0^t sin(sqrt(2k)(t-s)) factor ds = value; lower <= w - w_h <= upper for t >= 0
        parts=(Part("factor", "cos(sqrt(2*k)*t)", ("k", "t", "s"), line=564, corrected="cos(sqrt(2*k)*s)"),
               Part("value", "t/2*sin(sqrt(2*k)*t)", ("k", "t"), line=564),
               Part("lower", "(-alpha + k*A*sin(sqrt(2*k)*t))*t", ("alpha", "k", "A", "t"), line=568,
                    corrected="(-alpha + k*A*sin(sqrt(2*k)*t))*t/sqrt(2*k)"),
               Part("upper", "(alpha + k*A*sin(sqrt(2*k)*t))*t", ("alpha", "k", "A", "t"), line=568,
                    corrected="(alpha + k*A*sin(sqrt(2*k)*t))*t/sqrt(2*k)")),
    ),
    Statement(
        id="stmt:res-th", kind=Kind.STATEMENT, section=SECTION, title="The sequences t_h and tau_h",
        printed=(r"t_h\coloneqq \frac{1}{\sqrt{2k}}(2h+1/2)\pi:\ \lim_{h\to +\infty}w(t_h)=+\infty;\quad "
                 r"\tau_h\coloneqq t_h+\frac{\pi}{\sqrt{2k}}:\ \lim_{h\to+\infty} w(\tau_h)=-\infty"),
        uses=("stmt:res-integral",),
        # the sequences along which w -> +infinity (t_h) and -infinity (tau_h, in terms of t_h)
        parts=(Part("t_h", "(2*h + 1/2)*pi/sqrt(2*k)", ("h", "k"), line=570),
               Part("tau_h", "t_h + pi/sqrt(2*k)", ("t_h", "k"), line=574)),
    ),
    Statement(
        id="stmt:res-alpha", kind=Kind.STATEMENT, section=SECTION, title="The bound alpha of the simulated law",
        printed=(r"k=2,\ A=3,\ F_1=F_2=\tfrac{1}{4}\arctan(v)(5-\arctan(v)):\quad \alpha=\frac{5}{4}\pi+"
                 r"\frac{\pi^2}{8}\in (0,6)"),
        uses=("eq:bound",),
        # a constant alpha with |F_1| + |F_2| <= alpha < kA = 6 for the simulated law
        parts=(Part("alpha", "5*pi/4 + pi**2/8", (), line=576),),
    ),
    Statement(
        id="stmt:nonresonant", kind=Kind.REMARK, section=SECTION, title="Off resonance a periodic attractor seems to exist",
        printed=(r"If we eliminate the resonance \dots considering for example $L_1(t)=\cos(t)$, the numerical "
                 r"simulations \dots suggest the possible existence of a global periodic attractor."),
        uses=("ex:resonance",),
    ),
    Statement(
        id="rem:displacement", kind=Kind.REMARK, section=SECTION, title="Positions as displacements",
        printed=(r"Any choice of the reference configuration $\xi$ leads to the very same dynamics \eqref{eqcrawl}, "
                 r"up to embedding the constant $\xi_{i+1}-\xi_i$ in $L_i(t)$."),
        uses=("eqcrawl", "eq:Aenergy"),
    ),
)
