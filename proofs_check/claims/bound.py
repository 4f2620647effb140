"""Claims of Section 5, "Existence of a limit relative-periodic behaviour" (sec:bound)."""

from proofs_check.checks.certified.bound import (
    check_attractor_viscous_certified,
    check_stiffbody_certified,
    check_viscous_remarks,
)
from proofs_check.checks.numeric.bound import (
    check_attractor_stiff,
    check_attractor_viscous,
    check_weaker_A6_numeric,
)
from proofs_check.checks.properties.bound import (
    check_prop_stiff_dissipative,
    check_prop_viscous,
)
from proofs_check.checks.properties.stiff import check_prop_stiff_dotV
from proofs_check.checks.symbolic.bound import (
    check_equal_masses_needed,
    check_initialvalue,
    check_stiffbody,
    check_weakest_stiff,
)
from proofs_check.checks.symbolic.stiff import check_B_symmetry, check_vsteep
from proofs_check.claims.registry import Claim, certified, numeric, prop, symbolic
from proofs_check.results import Kind

SECTION = "5. Existence of a limit relative-periodic behaviour"

CLAIMS: tuple[Claim, ...] = (
    Claim(
        id="th:attractor_viscous", kind=Kind.THEOREM, section=SECTION, title="Attractor for time-dependent viscous friction",
        printed=(r"Assume (A4), (A5) and $F(t,v)=\V(t)v$ \eqref{eq:viscous} with $\mu_i\in L^\infty(\R,[0,+\infty))$ "
                 r"$T$-periodic. Then \eqref{eqcrawl} admits a unique, globally asymptotically stable, relative-periodic "
                 r"behaviour and the convergences \eqref{eq:conv_shape}--\eqref{eq:conv_vel} are exponential."),
        uses=("hyp:A4", "hyp:A5", "eq:viscous", "cor:contrazione_lip", "cor:Massera_loc", "eq:linear_homogeneous"),
        checks=(certified(check_attractor_viscous_certified), numeric(check_attractor_viscous), prop(check_prop_viscous),),
    ),
    Claim(
        id="eq:viscous", kind=Kind.HYPOTHESIS, section=SECTION, title="Time-dependent viscous friction",
        printed=(r"F(t,v)=\diag(\mu_1(t),\cdots,\mu_n(t))\,v\coloneqq \V(t) \,v;\ \text{(A1)--(A3) automatic; (A4) "
                 r"iff } \mu_i(t)\geq \hat \mu"),
        checks=(certified(check_viscous_remarks),),
    ),
    Claim(
        id="hyp:stiffbody", kind=Kind.HYPOTHESIS, section=SECTION, title="(A6) Equal blocks and a stiff body",
        printed=(r"$m_1=\cdots= m_n\eqqcolon \bar{m}$, $F_1=\dots=F_n\eqqcolon f$, $f$ $C_f$-Lipschitz in $u$ "
                 r"uniformly in $t$, with $C_f<4k(1-\cos\frac{\pi}{n-1})$, $k>0$ the minimum eigenvalue of $\Ash$"),
        checks=(symbolic(check_stiffbody), certified(check_stiffbody_certified), symbolic(check_weakest_stiff), symbolic(check_equal_masses_needed), numeric(check_weaker_A6_numeric),),
    ),
    Claim(
        id="th:attractor_stiff", kind=Kind.THEOREM, section=SECTION, title="Attractor for a stiff body",
        printed=(r"Under the assumptions of Section~\ref{sec:model} and \ref{hyp:stiffbody}, \eqref{eqcrawl} admits a "
                 r"unique, globally asymptotically stable, relative-periodic behaviour."),
        uses=("lemma:stiff_dissip", "cor:Massera_loc", "hyp:stiffbody"),
        checks=(numeric(check_attractor_stiff), prop(check_prop_stiff_dissipative),),
    ),
    Claim(
        id="lemma:stiff_dissip", kind=Kind.LEMMA, section=SECTION, title="Point dissipativity for a stiff body",
        printed=(r"Under the assumptions of Section~\ref{sec:model} and \ref{hyp:stiffbody} there is a compact "
                 r"$K\subset \R^{2n-1}$ such that every solution of \eqref{eq:reduced} satisfies $(z(t),v(t))\in K$ "
                 r"for every $t\geq t_0(z_0,v_0)$."),
        uses=("hyp:stiffbody", "eq:z_second_order", "eq:delta_cond", "stmt:eig-PPT", "stmt:lambda-min-B",
              "eq:Vcoerc", "eq:dotV", "eq:Vsteep", "eq:1card_bis", "eq:baric_dissip", "stmt:stiff-beta",
              "eq:baric_bound"),
        checks=(symbolic(check_B_symmetry), symbolic(check_vsteep), prop(check_prop_stiff_dotV), prop(check_prop_stiff_dissipative),),
    ),
    Claim(
        id="eq:initialvalue", kind=Kind.DEFINITION, section=SECTION, title="The initial value",
        printed=r"(z(0),v(0))=(z_0,v_0)\in \R^{2n-1}",
        checks=(symbolic(check_initialvalue),),
    ),
)
