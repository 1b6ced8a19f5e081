"""Comparison with Padfield's Helisim Bo105 tables (Appendix 4B.3; heliflight/reference).

The measure (issue 11): at 0, 40, 80 and 120 kt, straight and level at sea level,
- each of the KEY_ELEMENTS of A and B agrees when |heliflight - Helisim| <= 10% of the larger of
  |Helisim| and 10% of the element's largest |Helisim| over the speeds (so that an element that
  passes through zero is not judged by its smallest value);
- each eigenvalue of Helisim's A is matched one to one (greedily, largest first) to the nearest
  of heliflight's and agrees when the distance is at most 10% of its magnitude;
- the trim pitch and roll attitudes agree with those implied by the tables' gravity and
  kinematic terms (tan Phi = -Z_phi / Y_phi, tan Theta = -Z_theta / (-X_theta cos Phi)) within
  ATTITUDE_TOLERANCE.
``python -m heliflight.validation`` writes docs/validation.md and its figures from this module;
the explanations of the elements still outside 10% are EXPLANATIONS (tests check that every
failing element has one).
"""

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from heliflight.linearize import COLUMN_NAMES, CONTROL_NAMES, ROW_NAMES
from heliflight.modes import format_eigenvalue

REFERENCE = Path(__file__).resolve().parent / "reference" / "helisim_bo105_AB.csv"
KEY_ELEMENTS = (
    "X_u", "X_w", "Z_u", "Z_w", "M_u", "M_w", "M_q", "M_p", "Y_v", "L_v", "L_p", "L_q", "N_v",
    "N_p", "N_r", "X_th1s", "Z_th0", "M_th0", "M_th1s", "M_th1c", "L_th1s", "L_th1c", "L_th0T",
    "N_th0", "N_th0T", "Y_th0T", "Y_th1c",
)  # fmt: skip
RELATIVE_TOLERANCE = 0.10
FLOOR_FRACTION = 0.10  # of the element's largest |Helisim| over the speeds
ATTITUDE_TOLERANCE = np.radians(0.5)


def load_helisim(path=REFERENCE) -> dict:
    """{speed_kt: (A 8x8, B 8x4)} from the shipped CSV (a copy of shared/reference)."""
    tables = {}
    rows = {name: i for i, name in enumerate(ROW_NAMES)}
    columns = {name: j for j, name in enumerate(COLUMN_NAMES)}
    controls = {name: j for j, name in enumerate(CONTROL_NAMES)}
    with open(path, newline="") as handle:
        for entry in csv.DictReader(handle):
            speed = int(entry["airspeed_kt"])
            a, b = tables.setdefault(speed, (np.zeros((8, 8)), np.zeros((8, 4))))
            row, column = entry["element"].split("_", 1)
            if entry["matrix"] == "A":
                a[rows[row], columns[column]] = float(entry["value"])
            else:
                b[rows[row], controls[column]] = float(entry["value"])
    return tables


def element(a, b, name: str) -> float:
    row, column = name.split("_", 1)
    i = ROW_NAMES.index(row)
    if column in COLUMN_NAMES:
        return float(a[i, COLUMN_NAMES.index(column)])
    return float(b[i, CONTROL_NAMES.index(column)])


def implied_attitudes(a) -> tuple:
    """(pitch, roll) [rad] of the trim from the gravity terms of an 8-state A."""
    x_theta, z_theta = a[0, COLUMN_NAMES.index("theta")], a[1, COLUMN_NAMES.index("theta")]
    y_phi, z_phi = a[4, COLUMN_NAMES.index("phi")], a[1, COLUMN_NAMES.index("phi")]
    roll = np.arctan2(-z_phi, y_phi)
    return float(np.arctan2(-z_theta, -x_theta * np.cos(roll))), float(roll)


def match_eigenvalues(reference, ours) -> list:
    """[(Helisim's, heliflight's)] matched one to one, Helisim's largest first."""
    left, pairs = list(ours), []
    for e in sorted(reference, key=lambda e: (-abs(e), e.imag)):
        k = int(np.argmin([abs(e - x) for x in left]))
        pairs.append((complex(e), complex(left.pop(k))))
    return pairs


@dataclass(frozen=True)
class Agreement:
    """The measure at each speed: ``elements[speed][name] = (ours, Helisim's, agrees)``,
    ``eigenvalues[speed] = [(Helisim's, ours, agrees)]``, ``attitudes[speed] = (pitch error,
    roll error)`` [rad]."""

    elements: dict = field(repr=False)
    eigenvalues: dict = field(repr=False)
    attitudes: dict = field(repr=False)

    @property
    def element_share(self) -> float:
        flags = [ok for row in self.elements.values() for *_, ok in row.values()]
        return sum(flags) / len(flags)

    @property
    def eigenvalue_share(self) -> float:
        flags = [ok for row in self.eigenvalues.values() for *_, ok in row]
        return sum(flags) / len(flags)

    @property
    def worst_attitude_error(self) -> float:
        return max(abs(e) for pair in self.attitudes.values() for e in pair)

    def outside(self) -> dict:
        """{element: [speeds where it is outside 10%]}."""
        found = {}
        for speed, row in self.elements.items():
            for name, (*_, ok) in row.items():
                if not ok:
                    found.setdefault(name, []).append(speed)
        return found


def agreement(models: dict, helisim: dict) -> Agreement:
    """The measure for ``models`` {speed_kt: heliflight.linearize.Linearization} at Helisim's
    speeds."""
    speeds = sorted(helisim)
    largest = {k: max(abs(element(*helisim[s], k)) for s in speeds) for k in KEY_ELEMENTS}
    elements, eigenvalues, attitudes = {}, {}, {}
    for speed in speeds:
        a_ref, b_ref = helisim[speed]
        model = models[speed]
        row = {}
        for name in KEY_ELEMENTS:
            ours, theirs = element(model.A, model.B, name), element(a_ref, b_ref, name)
            scale = max(abs(theirs), FLOOR_FRACTION * largest[name])
            row[name] = (ours, theirs, abs(ours - theirs) <= RELATIVE_TOLERANCE * scale)
        elements[speed] = row
        pairs = match_eigenvalues(np.linalg.eigvals(a_ref), model.eigenvalues)
        eigenvalues[speed] = [(e, x, abs(x - e) <= RELATIVE_TOLERANCE * abs(e)) for e, x in pairs]
        pitch, roll = implied_attitudes(a_ref)
        mine = model.trim_attitudes
        attitudes[speed] = (mine["pitch_attitude"] - pitch, mine["roll_attitude"] - roll)
    return Agreement(elements, eigenvalues, attitudes)


def bo105_models(reduction="padfield", speeds=None, aircraft=None) -> dict:
    """{speed_kt: Linearization} of the shipped Bo105 (or ``aircraft``), trimmed straight and
    level at sea level, at ``speeds`` (default: Helisim's)."""
    from heliflight import load_aircraft
    from heliflight.linearize import linearize
    from heliflight.trim import trim_sweep

    aircraft = aircraft or load_aircraft("bo105")
    speeds = sorted(load_helisim()) if speeds is None else list(speeds)
    trims = trim_sweep(aircraft, speeds)
    pairs = zip(speeds, trims, strict=True)
    return {s: linearize(aircraft, t, reduction=reduction) for s, t in pairs}


# Why each element still outside 10% departs (docs/validation.md), by element.
EXPLANATIONS = {
    "N_v": (
        "hover only (within 5% from 40 kt): in hover N_v is the small remainder (-0.010 1/(m s) "
        "against Helisim's -0.017) of the tail rotor's response at fixed inflow (+0.150) and its "
        "inflow's response (-0.133), with the main rotor's wake skew (-0.024); 5% of either "
        "tail-rotor term is the whole difference. With Pitt-Peters' skew gradient it was 1.26 "
        "of Helisim's, with Coleman's 0.58: this derivative alone would want one in between."
    ),
    "Z_u": (
        "hover only (within 1% from 40 kt): 0.0057 against Helisim's 0.0091 1/s, below 5% of the "
        "largest Z_u; the remainder of the thrust's rise with the hub's forward speed (+0.036) "
        "and the uniform inflow's response to it (-0.029)."
    ),
    "L_q": (
        "hover only (within 8% from 40 kt): 1.20 of Helisim's; the roll moment of a pitch rate "
        "is the hub's direct response (+0.96 1/s) less that of the wake skew the hub's forward "
        "velocity at hub height creates (-0.57), and Helisim's value needs a skew share 0.10 "
        "larger, as N_v does, while M_p, the lateral counterpart, agrees within 10%."
    ),
    "M_w": (
        "1.17 and 1.15 of Helisim's (within 1% at 40 kt): 0.003 and 0.006 1/(m s) above it, "
        "9-13% of the fuselage's destabilising share (0.035, 0.047 1/(m s), its moment slope "
        "read as N ft) and 5-7% of the tailplane's stabilising one. Before Coleman's skew it "
        "was 0.011-0.015 above at every forward speed; the rest is within what the reading of "
        "the fuselage data leaves open (Data and conventions: fuselage moments)."
    ),
    "X_w": (
        "small (|X_w| < 0.013 1/s) and the difference of the fuselage's drag "
        "slope (about -0.009 1/s at 80 kt), the rotor's thrust tilt and the inflow's response; "
        "10% in any of them moves the sum by 20-60%."
    ),
}

DATA_DECISIONS = """\
## Data and conventions (all three aircraft)

Each change is recorded in the aircraft files with its source; none was tuned to a table.

- **Fin incidence.** The HEROES transcription writes the fin side force Y = q S a (beta_fn0 -
  beta) (its stabiliser rolled by Gamma = pi/2: positive incidence turns the leading edge to
  starboard); heliflight writes Y = -q S a (beta_0fn + beta). The same fin is therefore
  beta_0fn = -beta_fn0: Bo105 -0.08116, Lynx +0.0524, Puma -0.0175 rad (one conversion for all
  three; the Puma's value is rigidPuma.m's +0.0175, the transcription the reference file
  follows; HEROES' earlier Puma.m has -0.0175). With it the Bo105's N_u changes sign to
  Helisim's. After the conversion the Lynx and Puma fins load their tail rotors slightly at zero
  sideslip (the Bo105's unloads it); we have no Lynx or Puma table to check this against.
- **Tail rotor as Padfield defines it.** Padfield's data have no delta_3 and no fin blockage
  (null in the reference file; HEROES' list of Helisim's Lynx variables has delta3 "we do not
  have this variable"): both are 0 in the shipped files. Our former estimates (45 deg, 0.1) are
  documented options (`Aircraft.with_parameters(tail_rotor_delta_3=0.785, fin_blockage=0.1)`).
- **Tail-rotor collective sign.** Padfield's tables use one convention for every aircraft:
  positive theta_0T gives starboard thrust (Y_th0T > 0, N_th0T < 0), the clockwise Puma included,
  so the Puma trims with theta_0T < 0. heliflight now does the same for either sense of rotation
  (derivation/tail_rotor.py; the pedal gearing and the yaw rate feedback follow,
  derivation/controls.py; docs/conventions.md).
- **Fuselage moments.** The force polynomials fit as N at 30.48 m/s (X_u, Y_v agree). The Bo105's
  moment polynomials read as N m give slopes of 12,752 and -10,028 N m/rad at 30.48 m/s; Munk's
  slender-body couple 2 q V (k2 - k1) for its fuselage (about 5.7 m^3 from the transcription's
  7.5 m^2 plan, 8.3 m^2 side area and 8.56 m length, k2 - k1 about 0.9) is about 5,800 N m/rad.
  A fuselage's viscous cross-flow acts aft of the cg and reduces Munk's destabilising couple,
  so slopes of 2.2 and 1.7 times it are not physical; read as N ft (x 0.3048) they are 0.67 and
  0.52 of it, and pitch and yaw then need the same factor, as the tables imply (0.28-0.40 for
  both). We adopt the N ft reading for the Bo105's eight moment coefficients. The Puma's, read
  as N m, are already 0.20 (pitch) and 0.56 (yaw) of Munk's couple for its 42 m^3, and as N ft
  would be 0.06 and 0.17: they stay N m. The Lynx has no published fuselage data: its
  coefficients are the Bo105's (moments read as N ft) scaled by geometric similarity, lengths
  by R_Lynx / R_Bo105 = 1.3035, forces by its square and moments by its cube.
- **Rotor downwash on the airframe.** Padfield's Helisim data (and HEROES' list of Helisim's
  variables) define no downwash factor for the fuselage or tailplane; our former estimates
  (1 + d / sqrt(d^2 + R^2), momentum theory) are documented options, the shipped aircraft have
  none. In hover the tables' heave and collective derivatives are the isolated rotor's (Z_th0,
  M_th0 agree to 1% without downwash, 5% and 29% off with it).
- **Distances from the cg.** Padfield's l_T, l_tp and l_fn are measured from the reference
  point under the hub, of which x_cg is the cg's position: each becomes l + x_cg from the cg.
- **x_cg sign** (unchanged): positive is the cg forward of the hub (HEROES' xcg, and the hover
  pitch attitude, which heliflight reproduces within 0.01 deg).
- **Puma fin lift curve.** The transcription's C_L = 3.5 (11.143 beta^3 - 85.714 beta^5) has no
  linear term; a dropped "beta +" restores C_L = 3.5 (beta + 11.143 beta^3 - 85.714 beta^5),
  peaking at 1.39 near 18 deg. heliflight's lifting surfaces have no fifth-order term, so the
  Puma fin keeps the linear slope 3.5 (the same at small sideslip; above about 10 deg the
  restored curve is stronger).
"""

UH60A_DATA = """\
## The UH-60A: data from NASA's GenHel configuration, estimates labelled

heliflight/aircraft/uh60a.toml takes the public configuration of NASA TM-85890 (GenHel, Tables
1-2) as transcribed in shared/reference/uh60a.yaml (medium trust); GenHel's own trim and
derivative results are kept for independent checks and were not looked up. Every value carries
its source in the file; the decisions:

- **Rotor as it is.** Articulated: hinge offset e = 0.04659 R = 0.381 m, hub_stiffness 0 (the
  Level 1 rotor with hinge offset, derivation/rotor.py), four blades, R = 8.178 m,
  c = 0.527 m (the source's solidity 0.0821 agrees), Omega = 27 rad/s, a_0 = 5.73, shaft tilt
  3 deg forward, anticlockwise. Twist -18 deg: the source's equivalent linear twist of the
  non-linear SC1095 blade (departure: linear), referenced, as every shipped twist, at r = 0, so
  the collective theta_0 is the root pitch (the 3/4-radius pitch is theta_0 - 13.5 deg).
- **Blade inertia from the Lock number.** I_beta = rho_0 c a_0 R^4 / gamma = 2019.4 kg m^2
  (gamma = 8.1936 at rho_0 = 1.225 kg/m^3, R^4 as in derivation/rotor.py's gamma); M_beta =
  (3/2) I_beta / (R - e) = 388.5 kg m for a uniform blade from the hinge (estimate), which gives
  lambda_beta^2 = 1 + 3 e / (2 (R - e)) = 1.073 (lambda_beta = 1.036/rev). The tail rotor's
  I_betaT = 4.05 kg m^2 from gamma_T = 3.3783 and c_T = 0.2468 m (the source's solidity 0.1875
  with four blades, an estimate); gear ratio 124.62 / 27 = 4.616.
- **Distances from the cg.** Stations grow aft and waterlines up (inches): each distance is the
  difference from the cg's (STA 360.4, WL 247.2) times 0.0254 m. Hub STA 341.2 WL 315.0: the cg
  is 0.488 m aft of the hub (cg_forward_of_hub = -0.488 m), 1.722 m below it; tail-rotor hub
  STA 732.0 WL 324.7: 9.439 m aft, 1.969 m above (the source's derived 9.44, 1.722, 1.969 m).
- **Tail rotor canted 20 deg** (tail_rotor_cant, derivation/tail_rotor.py): its thrust leans
  from starboard up by 20 deg and lifts. Its -18 deg twist is not modelled (the tail rotor is
  untwisted); no delta_3 and no fin blockage (not in the source), as the other shipped files.
- **Rigging.** Lever down at the source's theta_0 = 0.2286 rad and 0.02792 rad per inch of lever
  over an estimated 10 in; cyclic gains CK1 = 0.04939 and CK2 = 0.02792 rad/in over estimated
  +/-5 and +/-4.5 in; pedals centred at the source's theta_T = 0.1743 rad with 0.07734 rad/in
  over an estimated +/-2.5 in. The source's mixing gains (Table 2) belong to GenHel's mixer,
  whose structure is not in it: not mapped (no mixing).
- **Estimates (not in the source).** Airframe aerodynamics: the Puma's Table 4B.3 fuselage
  polynomials (a fuselage of the same size and class) scaled by the length ratio 15.26 / 14.06
  (forces by its square, moments by its cube), the drag at zero incidence from a drag area
  f = 2.4 m^2; stabilator 4.18 m^2 with a slope 3.5 /rad at a fixed 0 deg (GenHel's
  airspeed-scheduled stabilator is not in the source and not modelled); fin 3.0 m^2, 2.5 /rad;
  their positions from recalled three-view data. Profile drag delta_0 = 0.008 (SC1095) and
  delta_2 = 9.5 (the Puma's); engines 2 x 1163 kW (T700-GE-700); drivetrain, governor and
  actuators as the other files; lag hinge at the flap offset (nu_zeta^2 = 1.5 e / (1 - e)) with
  15% damping; tail-wheel gear from recalled dimensions, standing level. No downwash on the
  airframe, as the other shipped files.
"""

EIGENVALUE_NOTES = """\
Every Helisim eigenvalue is matched within 10% (padfield reduction). With Pitt-Peters' skew
gradient the two hover oscillations (13-15% off, set by the hover M_u and L_v), the heave
subsidence at 40-120 kt (11-14%, M_w), the 120 kt phugoid (12%) and the spiral near zero were
outside.
"""

REDUCTION_NOTES = """\
## The 8-state reductions

`linearize(aircraft, trim, reduction=...)` (and `--reduction`) offers two; both eliminate the
rotor, inflow, drivetrain and actuator states quasi-statically (a Schur complement, not a
truncation), and `make demo`, the CLI and this comparison use the default, `padfield`.

- **`padfield`** (the default): the model behind Padfield's 8-state tables, as the tables imply
  (derivation/aircraft.py, the padfield variant, trimmed on its own from the full model's trim):
  1. quasi-steady flapping without the hub's angular acceleration (Padfield's quasi-steady
     rotor): M_th1c, L_th1s, M_q and L_p within 4%;
  2. inflow forced by the thrust alone: uniform momentum inflow and Coleman's wake-skew
     harmonic lambda_1c = tan(chi / 2) lambda_0 (Coleman, Feingold & Stempin 1945), no
     moment-driven harmonics: Z_w and Z_th0 within 1%. The skew gradient is inferred from the
     tables: with Pitt-Peters' (15 pi / 32) tan(chi / 2) lambda_0, 1.47 times Coleman's, M_th0
     was 1.16, 1.06 and 1.03 of Helisim's at 40, 80 and 120 kt, and the excess was 0.32, 0.32
     and 0.31 of the skew's share of M_th0, the 1 - 1 / 1.47 = 0.32 that Coleman's removes; the
     hover X_u, M_u, L_v (1.16-1.17) and M_p (0.33) and the 40 kt M_w (2.08) and X_w (0.54)
     came within 10% with it, and every eigenvalue did (from 66%). Nothing else changed: the
     skew gain is a model form (Coleman's or Pitt-Peters'), not a fitted number;
  3. the rotor's in-plane force is the thrust tilted with the tip-path plane plus the profile H
     force: X_th1s and Y_th1c within 1% (strip theory's induced-drag and coning terms made
     them 1.1-1.25 times Helisim's), and the trim pitch attitude within 0.1 deg at 80-120 kt;
  4. angular quantities do not pass through the shaft tilt: the rotor sees the body roll rate
     without the yaw rate's component about the tilted hub x axis (which gave L_r = -0.6 1/s
     against Helisim's +0.13 to +0.40, and N_r 1.12-1.4 times Helisim's through I_xz), and the
     spring hub moments act in body axes without the yaw component of the rolling moment (which
     made hover N_v 1.6 times Helisim's).
- **`full`**: the full model's own physics, eliminated as it is: flap dynamics with the hub's
  angular acceleration, Pitt-Peters harmonics forced by the aerodynamic hub moments, the strip
  theory in-plane forces and the exact rigid-body kinematics of the tilted shaft. It is the
  better physics where the two differ (items 3 and 4 are Helisim's simplifications, item 1
  Padfield's quasi-steady approximation); it agrees less with the tables (below).

The default is `padfield` because the 8-state model is Padfield's construct and users compare
it with his tables and figures; `full` is there for control design on the model that simulates.
"""


def _plot(models_by_reduction, helisim, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from heliflight.files import atomic_write

    speeds = sorted(next(iter(models_by_reduction.values())))
    fig, axes = plt.subplots(4, 7, figsize=(20, 11), sharex=True)
    styles = {"padfield": "-", "full": "--"}
    for ax, name in zip(axes.flat, KEY_ELEMENTS, strict=False):
        for reduction, models in models_by_reduction.items():
            values = [element(models[s].A, models[s].B, name) for s in speeds]
            ax.plot(speeds, values, styles[reduction], label=f"heliflight, {reduction}")
        points = sorted(helisim)
        ax.plot(points, [element(*helisim[s], name) for s in points], "ko", label="Helisim")
        ax.set_title(name)
        ax.grid(True)
    axes.flat[-1].axis("off")
    axes.flat[0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("airspeed [kt]")
    fig.suptitle("Bo105: 8-state derivatives against Padfield's Helisim (App. 4B.3)")
    fig.tight_layout()
    derivative_plot = atomic_write(
        out / "validation_bo105.png", lambda tmp: fig.savefig(tmp, format="png", dpi=80)
    )
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 6))
    models = models_by_reduction["padfield"]
    for s in speeds:
        e = models[s].eigenvalues
        ax.plot(e.real, e.imag, ".", color=plt.cm.viridis(s / max(speeds)), ms=5)
    for s in sorted(helisim):
        e = np.linalg.eigvals(helisim[s][0])
        ax.plot(e.real, e.imag, "kx", ms=7)
    ax.plot([], [], "k.", label="heliflight (padfield), 0-140 kt, light = fast")
    ax.plot([], [], "kx", label="Helisim, 0/40/80/120 kt")
    ax.axvline(0, color="k", lw=0.8)
    ax.set(xlabel="real [1/s]", ylabel="imaginary [rad/s]", title="Bo105 eigenvalues")
    ax.grid(True)
    ax.legend(fontsize=8)
    fig.tight_layout()
    eigen_plot = atomic_write(
        out / "validation_bo105_eigenvalues.png", lambda tmp: fig.savefig(tmp, format="png", dpi=90)
    )
    plt.close(fig)
    return derivative_plot, eigen_plot


def tables_markdown(agreement_, title) -> list:
    """Markdown lines: the elements, eigenvalues and attitudes of an Agreement."""
    lines = [f"### {title}", ""]
    speeds = sorted(agreement_.elements)
    lines += ["| element | " + " | ".join(f"{s} kt: heliflight / Helisim" for s in speeds) + " |"]
    lines += ["|---" * (len(speeds) + 1) + "|"]
    for name in KEY_ELEMENTS:
        cells = []
        for s in speeds:
            ours, theirs, ok = agreement_.elements[s][name]
            cells.append(f"{ours:.4g} / {theirs:.4g}{'' if ok else ' **x**'}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "| speed | eigenvalues, Helisim -> heliflight (**x**: outside 10%) |"]
    lines += ["|---|---|"]
    for s in speeds:
        pairs = [p for p in agreement_.eigenvalues[s] if p[0].imag >= 0]
        text = "; ".join(f"{e:.3f} -> {x:.3f}{'' if ok else ' **x**'}" for e, x, ok in pairs)
        lines.append(f"| {s} kt | {text} |")
    lines += ["", "| speed | trim pitch, roll attitude error [deg] |", "|---|---|"]
    for s in speeds:
        pitch, roll = np.degrees(agreement_.attitudes[s])
        lines.append(f"| {s} kt | {pitch:+.2f}, {roll:+.2f} |")
    return lines + [""]


def _summary(name, agreement_):
    return (
        f"| {name} | {agreement_.element_share:.0%} | {agreement_.eigenvalue_share:.0%} | "
        f"{np.degrees(agreement_.worst_attitude_error):.2f} |"
    )


def _other_aircraft_lines():
    from heliflight import load_aircraft
    from heliflight.linearize import linearize
    from heliflight.trim import trim_sweep
    from heliflight.units import KNOT

    lines = [
        "## The Lynx and the Puma: the same data checks, no tables",
        "",
        "Their data went through the same conversions (fin incidence, tail rotor without delta_3",
        "and blockage, tail-rotor collective sign, no downwash, distances from the cg; the Lynx",
        "fuselage scaled from the corrected Bo105's). We have no Helisim tables for them (they",
        "are kept for independent checks). Trims of the padfield variant (the model of",
        "Padfield's tables) straight and level at sea level, and its modes:",
        "",
        "| aircraft | speed [kt] | pitch [deg] | roll [deg] | theta_0 [deg] | theta_0T [deg] |"
        " modes |",
        "|---|---|---|---|---|---|---|",
    ]
    for name in ("lynx", "puma"):
        aircraft = load_aircraft(name)
        for result in trim_sweep(aircraft, (0, 60, 120), model="padfield"):
            model = linearize(aircraft, result)
            modes = ", ".join(f"{m.name} {format_eigenvalue(m.eigenvalue, 2)}" for m in model.modes)
            lines.append(
                f"| {aircraft.name} | {result.condition['airspeed'] / KNOT:.0f} | "
                f"{np.degrees(result.states['pitch_attitude']):.2f} | "
                f"{np.degrees(result.states['roll_attitude']):.2f} | "
                f"{np.degrees(result.controls['collective_pitch']):.2f} | "
                f"{np.degrees(result.controls['tail_rotor_collective']):.2f} | {modes} |"
            )
    return lines + [""]


def _uh60a_lines():
    from heliflight import load_aircraft
    from heliflight.trim import trim_sweep
    from heliflight.units import KNOT

    lines = [
        UH60A_DATA,
        "Trims of the full model straight and level at sea level (flapping in hub axes):",
        "",
        "| speed [kt] | pitch [deg] | roll [deg] | theta_0 [deg] | theta_1s [deg] |"
        " theta_1c [deg] | theta_0T [deg] | beta_0 [deg] | beta_1c [deg] | beta_1s [deg] |"
        " power [kW] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    names = ("pitch_attitude", "roll_attitude")
    controls = ("collective_pitch", "longitudinal_cyclic", "lateral_cyclic")
    flapping = ("coning", "longitudinal_flapping", "lateral_flapping")
    for result in trim_sweep(load_aircraft("uh60a"), (0, 60, 120)):
        angles = [result.states[n] for n in names]
        angles += [result.controls[n] for n in (*controls, "tail_rotor_collective")]
        angles += [result.states[n] for n in flapping]
        cells = " | ".join(f"{np.degrees(a):.2f}" for a in angles)
        power = result.outputs["power_required"] / 1e3
        speed = result.condition["airspeed"] / KNOT
        lines.append(f"| {speed:.0f} | {cells} | {power:.0f} |")
    return lines + [""]


LEVEL2_NOTES = """\
## Level 1 against Level 2: the Bo105 with the blade-element rotor

`model="blade_element"` (derivation/blade_element.py): 4 individual blades, 16 Gauss-Legendre
stations (the aircraft file's `span_stations`), exact section angles, lift and drag from the
aircraft file's aerofoil table in angle of attack and Mach number (the Bo105's NACA 23012
estimate, heliflight/aircraft/aerofoils), Prandtl's tip loss on the lift, the aerodynamic span
from the root cut-out (0.98 m, an estimate), the same Pitt-Peters inflow, tail rotor, airframe
and drivetrain as Level 1. It is trimmed to its periodic solution and linearised averaged over
a revolution in multiblade coordinates, its rotor
eliminated quasi-statically (docs/periodic.md); the Level 1 column is the full model's "full"
reduction, which eliminates its rotor the same way. Helisim is a third model, not a target.

Why the two differ (each a modelling difference, none tuned):
- Level 1 integrates its loads in closed form after truncating them in small quantities (flap
  angle, inflow, blade pitch: first order in thrust, second in the in-plane forces and torque);
  Level 2 keeps the exact inflow angle atan2(U_P, U_T), the flap angle's sine and cosine and
  the yawed flow's chordwise speed, so the in-plane forces and torque differ most.
- Level 1's profile drag is delta_0 + delta_2 C_T^2 (the file's blade-averaged values); Level
  2's is the table's section drag at each element's angle of attack and Mach number (its
  quadratic rise, stall and compressibility drag), so the torque, the tail-rotor collective and
  the yaw balance differ, most at high thrust and speed.
- Level 2's lift is the table's (lift-curve slope 6.113 per rad at low Mach, rising with
  Prandtl-Glauert's factor, 1.14 at 0.75 R in hover, M = 0.48; stall near 16 deg; reversed
  flow), less the tip loss (Prandtl's factor) and the cut-out. The steeper slope outweighs the
  lost span: Level 2 trims with 1.6-1.7 deg less collective than Level 1 (table below; the
  split between the two effects is not measured here).
- Level 2's blades see the yaw rate in their rotational speed (Omega + r), Level 1's multiblade
  loads do not: hence its Z_r.
- Level 1 averages the loads over the disc; Level 2 sums 4 blades at their azimuths, whose
  4/rev ripple the averaged linearisation drops.
Not in Level 2 (a stated departure): the section pitching moment in any load (the blades are
rigid in pitch with prescribed controls; it would load only the pitch links).
"""


def _level2_lines():
    """Level 1 (full reduction) against Level 2 (blade_element) for the Bo105 at Helisim's
    speeds: trims, the key elements and the eigenvalues, beside Helisim's."""
    from heliflight import load_aircraft
    from heliflight.linearize import linearize
    from heliflight.trim import trim
    from heliflight.validation_limit import level1_limit_lines

    aircraft, helisim = load_aircraft("bo105"), load_helisim()
    speeds = sorted(helisim)
    level1 = bo105_models("full", speeds, aircraft)
    level2 = {}
    trims = {}
    for speed in speeds:
        trims[speed] = trim(aircraft, speed, model="blade_element")
        level2[speed] = linearize(aircraft, trims[speed], reduction="blade_element")
    lines = [LEVEL2_NOTES, "| model | key elements within 10% of Helisim | eigenvalues within 10% |"
             " worst attitude error [deg] |", "|---|---|---|---|"]  # fmt: skip
    lines += [_summary("Level 1 (full)", agreement(level1, helisim))]
    lines += [_summary("Level 2 (blade_element)", agreement(level2, helisim)), ""]
    angles = ("pitch_attitude", "roll_attitude")
    controls = (
        "collective_pitch",
        "longitudinal_cyclic",
        "lateral_cyclic",
        "tail_rotor_collective",
    )
    lines += ["Trim, Level 2 minus Level 1 [deg]:", "",
              "| speed [kt] | pitch | roll | theta_0 | theta_1s | theta_1c | theta_0T |",
              "|---|---|---|---|---|---|---|"]  # fmt: skip
    for speed in speeds:
        two, one = trims[speed], trims[speed].level1
        cells = [two.states[n] - one.states[n] for n in angles]
        cells += [two.controls[n] - one.controls[n] for n in controls]
        lines.append(f"| {speed} | " + " | ".join(f"{np.degrees(c):+.3f}" for c in cells) + " |")
    lines += ["", "Key elements (SI, per rad): Level 1 / Level 2 / Helisim:", "",
              "| element | " + " | ".join(f"{s} kt" for s in speeds) + " |",
              "|---|" + "---|" * len(speeds)]  # fmt: skip
    for name in KEY_ELEMENTS:
        cells = []
        for speed in speeds:
            one = element(level1[speed].A, level1[speed].B, name)
            two = element(level2[speed].A, level2[speed].B, name)
            cells.append(f"{one:.4g} / {two:.4g} / {element(*helisim[speed], name):.4g}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "Eigenvalues, Level 1 / Level 2 [1/s]:", ""]
    for speed in speeds:
        pairs = match_eigenvalues(level1[speed].eigenvalues, level2[speed].eigenvalues)
        text = "; ".join(
            f"{format_eigenvalue(a, spaced=True)} / {format_eigenvalue(b, spaced=True)}"
            for a, b in pairs
        )
        lines.append(f"- {speed} kt: {text}")
    return lines + ["", *level1_limit_lines(aircraft)]


def main(argv=None) -> int:
    """``python -m heliflight.validation [--out docs]``: docs/validation.md and its figures."""
    import argparse

    from heliflight.files import atomic_write_text

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--out", type=Path, default=Path("docs"))
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    helisim = load_helisim()
    speeds = list(range(0, 141, 10))
    models = {r: bo105_models(r, speeds) for r in ("padfield", "full")}
    results = {r: agreement(m, helisim) for r, m in models.items()}
    plots = _plot(models, helisim, args.out)
    padfield = results["padfield"]
    outside = padfield.outside()
    lines = [
        "# Validation: the Bo105 against Padfield's Helisim (Appendix 4B.3)",
        "",
        "Written by `python -m heliflight.validation` (do not edit by hand; the explanations",
        "live in heliflight/validation.py). Reference: `shared/reference/helisim_bo105_AB.csv`,",
        "shipped as heliflight/reference/helisim_bo105_AB.csv: Helisim's 8-state A and B at 0,",
        "40, 80 and 120 kt, straight and level at sea level. Nothing was tuned to the tables.",
        "",
        "The measure: each of the 27 key elements agrees within 10% of the larger of its",
        "Helisim value and 10% of its largest Helisim value over the four speeds; each Helisim",
        "eigenvalue, matched one to one with heliflight's, within 10% of its magnitude; the trim",
        "pitch and roll within 0.5 deg of those implied by the tables' gravity terms.",
        "tests/test_validation.py pins it.",
        "",
        "| reduction | key elements within 10% | eigenvalues within 10% | worst attitude error"
        " [deg] |",
        "|---|---|---|---|",
        _summary("padfield (default)", padfield),
        _summary("full", results["full"]),
        "",
        f"![derivatives against Helisim]({plots[0].name})",
        "",
        "Solid: padfield reduction; dashed: full; dots: Helisim.",
        "",
        f"![eigenvalues]({plots[1].name})",
        "",
        DATA_DECISIONS,
        REDUCTION_NOTES,
        "## Elements outside 10% (padfield reduction), and why",
        "",
    ]
    by_reason = {}
    for name, at in outside.items():
        by_reason.setdefault(EXPLANATIONS.get(name, "not yet explained."), []).append((name, at))
    for reason, names in by_reason.items():
        where = "; ".join(f"**{n}** ({', '.join(f'{s} kt' for s in at)})" for n, at in names)
        lines.append(f"- {where}: {reason}")
    lines += ["", EIGENVALUE_NOTES, "## The tables", ""]
    lines += tables_markdown(padfield, "padfield reduction (default)")
    lines += tables_markdown(results["full"], "full reduction")
    lines += _other_aircraft_lines()
    lines += _uh60a_lines()
    lines += _level2_lines()
    document = atomic_write_text(args.out / "validation.md", "\n".join(lines))
    for path in (*plots, document):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
