"""The claims of Section 6, "Time-dependent viscous friction" (sec:viscous), with Example ex:linear.

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "6. Time-dependent viscous friction"

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="eq:linear", kind=Kind.EQUATION, section=SECTION, title="The reduced system is linear",
        printed=(r"\dot{\eta}=\widetilde A(t)\eta+ \widetilde B(t),\quad \widetilde A(t)=\begin{bmatrix} 0 & P\\ "
                 r"-\mathbb{M}^{-1} P^\top \Ash & -\mathbb{M}^{-1}\V(t)\end{bmatrix},\quad \widetilde B(t)= "
                 r"\begin{bmatrix} 0\\ \mathbb{M}^{-1}\ell(t)\end{bmatrix}"),
        uses=("eq:reduced", "eq:viscous"),
        # row i of the velocity block of A~(t) eta + B~(t): the shape block -M^{-1} P^T A_sh z, the friction
        # block -M^{-1} V(t) v, the forcing M^{-1} l(t); and row i of the shape block P v
        # (n may appear in a revision: the rows are then judged for every n, not for one)
        parts=(Part("shape_block", "-PtAz_i/m_i", ("PtAz_i", "m_i", "n"), line=658),
               Part("friction_block", "-mu_i*v_i/m_i", ("mu_i", "v_i", "m_i", "n"), line=658),
               Part("forcing", "ell_i/m_i", ("ell_i", "m_i", "n"), line=662),
               Part("shape_rate", "v_next - v_i", ("v_next", "v_i", "n"), line=657)),
    ),
    Statement(
        id="eq:linear_homogeneous", kind=Kind.EQUATION, section=SECTION, title="The homogeneous system and its multipliers",
        printed=(r"\dot d=\widetilde{A}(t)d;\ \text{all characteristic multipliers have modulus less than one and }"
                 r"\norm{d(t)}\leq \norm{d(0)}Ke^{-\alpha t}"),
        uses=("eq:linear", "cor:contrazione_lip"),
    ),
    Statement(
        id="eq:1card", kind=Kind.EQUATION, section=SECTION, title="The barycentre equation",
        printed=r"\ddot{\bar x}(t)=-\frac{1}{M}\sum_{i=1}^n \mu_i(t)\dot x_i(t)",
        uses=("eq:2n_system",),
        # xbar'' = sum_i summand, v_i = x_i'
        parts=(Part("summand", "-mu_i*v_i/M", ("mu_i", "v_i", "M", "n"), line=685),),
    ),
    Statement(
        id="eq:baric_decomp", kind=Kind.EQUATION, section=SECTION, title="Positions relative to the barycentre",
        printed=(r"\alpha_i=\frac{1}{M}\sum_{j=1}^n m_j(x_i-x_j),\quad \alpha(t)=Q z(t)\ \text{for a constant } "
                 r"Q\in\R^{n\times(n-1)}"),
        # alpha_i = x_i - xbar = sum_j summand
        parts=(Part("summand", "m_j*(x_i - x_j)/M", ("m_j", "x_i", "x_j", "M"), line=689),),
    ),
    Statement(
        id="stmt:r-bound", kind=Kind.STATEMENT, section=SECTION, title="The barycentre equation in u and its rate r(t)",
        printed=(r"\dot u=-r(t)u(t)+b(t),\quad r(t)=\frac{1}{M}\sum_{i=1}^n \mu_i(t)>\frac{n\hat\mu}{M},\quad "
                 r"b(t)=-\frac{1}{M}\mathds{1}_n^\top\V(t)Q\dot z(t)"),
        uses=("eq:1card", "eq:baric_decomp", "eq:viscous"),
        # the claim r(t) <relation> lower_bound, for every admissible mu_i(t) >= mu_hat
        parts=(Part("relation", ">", line=700, corrected=">=", kind="relation"),
               Part("lower_bound", "n*mu_hat/M", ("n", "mu_hat", "M"), line=700)),
    ),
    Statement(
        id="eq:linearsol", kind=Kind.EQUATION, section=SECTION, title="Solutions of the barycentre equation",
        printed=r"u(t)=e^{-\int_{0}^{t}r(s)\dd s}u(0)+\int_{0}^{t}e^{-\int_{s}^{t}r(\tau)\dd \tau}b(s)\dd s",
        uses=("stmt:r-bound",),
        # u(t) = homogeneous u(0) + int_0^t kernel(t, s) b(s) ds, in R_t = int_0^t r, R_s = int_0^s r
        parts=(Part("homogeneous", "exp(-R_t)", ("R_t", "n"), line=705),
               Part("kernel", "exp(-(R_t - R_s))", ("R_t", "R_s", "n"), line=705)),
    ),
    Statement(
        id="prop:incomp", kind=Kind.PROPOSITION, section=SECTION, title="Constant viscous friction is incompetent",
        printed=(r"If $\V$ does not depend on time, the relative-periodic solutions satisfy $\int_0^T\dot{\bar x}^*"
                 r"(t)\dd t=0$, and every solution has $\lim_{t\to+\infty} (\bar x(t)-\bar x(0))/t=0$."),
        uses=("hyp:A4", "hyp:A5", "eq:viscous", "th:attractor_viscous", "eq:1card", "stmt:r-bound"),
        predicts="zero geometric phase: the limit gait does not advance, (x(t) - x(0))/t -> 0",
        assumes=("constant coefficients",),
    ),
    Statement(
        id="ex:linear", kind=Kind.EXAMPLE, section=SECTION, title="A competent viscous crawler",
        printed=(r"$n=2$, $m_1=m_2=1$, $\Ash= 1$, $\mu_1(t)=2+\sin 2\pi t$, $\mu_2(t)=2-\sin 2\pi t$, $L_1(t)="
                 r"5\cos 2\pi t$: all solutions converge to the same relative-periodic behaviour, and barycentre "
                 r"positions of two solutions may differ by a nonzero constant in the limit."),
        uses=("th:attractor_viscous", "eq:example"),
    ),
    Statement(
        id="eq:example", kind=Kind.EQUATION, section=SECTION, title="The system of Example ex:linear",
        printed=(r"\ddot{x}_1=-(2+\sin 2\pi t)\dot{x}_1-x_1+x_2+5\cos 2\pi t,\quad \ddot{x}_2=-(2-\sin 2\pi t)"
                 r"\dot{x}_2+x_1-x_2-5\cos 2\pi t"),
        uses=("eqcrawl", "eq:Aenergy"),
        # the forcing terms (the terms free of x, x') of the two equations
        parts=(Part("friction_1", "-(2 + sin(2*pi*t))*v1", ("t", "v1"), line=751),
               Part("elastic_1", "-x1 + x2", ("x1", "x2"), line=751),
               Part("forcing_1", "5*cos(2*pi*t)", ("t",), line=751, corrected="-5*cos(2*pi*t)"),
               Part("friction_2", "-(2 - sin(2*pi*t))*v2", ("t", "v2"), line=752),
               Part("elastic_2", "x1 - x2", ("x1", "x2"), line=752),
               Part("forcing_2", "-5*cos(2*pi*t)", ("t",), line=752, corrected="5*cos(2*pi*t)")),
    ),
    Statement(
        id="stmt:ex-linear-half-period", kind=Kind.STATEMENT, section=SECTION, title="The barycentre velocity converges to a 1/2-periodic cycle",
        printed=(r"while the shape converges to a $1$-periodic cycle, the velocity of the barycenter seems to "
                 r"converge to a $1/2$-periodic cycle"),
        uses=("ex:linear",),
    ),
    Statement(
        id="stmt:ex-linear-competent", kind=Kind.STATEMENT, section=SECTION, title="Nonzero limit average velocity",
        printed=(r"an effective discrete model of crawler employing time-dependent viscous friction to achieve a "
                 r"nonzero limit average velocity"),
        uses=("ex:linear",),
    ),
)
