"""The claims of Section 5, "Existence of a limit relative-periodic behaviour" (sec:bound).

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "5. Existence of a limit relative-periodic behaviour"

#: the hypotheses of Section 2, which the results of Section 5 assume
_BASE = ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5")

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="th:attractor_viscous", kind=Kind.THEOREM, section=SECTION, title="Attractor for time-dependent viscous friction",
        printed=(r"Assume (A4), (A5) and $F(t,v)=\V(t)v$ \eqref{eq:viscous} with $\mu_i\in L^\infty(\R,[0,+\infty))$ "
                 r"$T$-periodic. Then \eqref{eqcrawl} admits a unique, globally asymptotically stable, relative-periodic "
                 r"behaviour and the convergences \eqref{eq:conv_shape}--\eqref{eq:conv_vel} are exponential."),
        uses=("hyp:A4", "hyp:A5", "eq:viscous", "cor:contrazione_lip", "cor:Massera_loc", "eq:linear_homogeneous"),
        predicts="a unique globally attracting relative-periodic gait, reached exponentially fast",
    ),
    Statement(
        id="eq:viscous", kind=Kind.HYPOTHESIS, section=SECTION, title="Time-dependent viscous friction",
        printed=(r"F(t,v)=\diag(\mu_1(t),\cdots,\mu_n(t))\,v\coloneqq \V(t) \,v;\ \text{(A1)--(A3) automatic; (A4) "
                 r"iff } \mu_i(t)\geq \hat \mu"),
    ),
    Statement(
        id="hyp:stiffbody", kind=Kind.HYPOTHESIS, section=SECTION, title="(A6) Equal blocks and a stiff body",
        printed=(r"$m_1=\cdots= m_n\eqqcolon \bar{m}$, $F_1=\dots=F_n\eqqcolon f$, $f$ $C_f$-Lipschitz in $u$ "
                 r"uniformly in $t$, with $C_f<4k(1-\cos\frac{\pi}{n-1})$, $k>0$ the minimum eigenvalue of $\Ash$"),
        # the claim: C_f < threshold is what the proof of lemma:stiff_dissip (eq:dotV) needs
        parts=(Part("threshold", "4*k*(1 - cos(pi/(n - 1)))", ("k", "n"), line=617,
                    corrected="4*k*(1 - cos(pi/n))"),),
    ),
    Statement(
        id="th:attractor_stiff", kind=Kind.THEOREM, section=SECTION, title="Attractor for a stiff body",
        printed=(r"Under the assumptions of Section~\ref{sec:model} and \ref{hyp:stiffbody}, \eqref{eqcrawl} admits a "
                 r"unique, globally asymptotically stable, relative-periodic behaviour."),
        uses=_BASE + ("lemma:stiff_dissip", "cor:Massera_loc", "hyp:stiffbody"),
        predicts="a unique globally attracting relative-periodic gait",
    ),
    Statement(
        id="lemma:stiff_dissip", kind=Kind.LEMMA, section=SECTION, title="Point dissipativity for a stiff body",
        printed=(r"Under the assumptions of Section~\ref{sec:model} and \ref{hyp:stiffbody} there is a compact "
                 r"$K\subset \R^{2n-1}$ such that every solution of \eqref{eq:reduced} satisfies $(z(t),v(t))\in K$ "
                 r"for every $t\geq t_0(z_0,v_0)$."),
        uses=_BASE + ("hyp:stiffbody", "eq:z_second_order", "eq:delta_cond", "stmt:eig-PPT", "stmt:lambda-min-B",
              "eq:Vcoerc", "eq:dotV", "eq:Vsteep", "eq:1card_bis", "eq:baric_dissip", "stmt:stiff-beta",
              "eq:baric_bound"),
        predicts="a compact set that every solution of the reduced system enters and stays in",
    ),
    Statement(
        id="eq:initialvalue", kind=Kind.DEFINITION, section=SECTION, title="The initial value",
        printed=r"(z(0),v(0))=(z_0,v_0)\in \R^{2n-1}",
        # the dimension of the reduced state (z, v)
        parts=(Part("dimension", "2*n - 1", ("n",), line=631),),
    ),
)
