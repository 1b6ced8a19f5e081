"""The Level 1 full model rewritten in individual blade coordinates (a test model for
heliflight.periodic_trim, independent of the Level 2 rotor): the state is AIRCRAFT_STATE with
the multiblade flapping (beta_0, beta_1c, beta_1s and their rates) replaced by N_b blade flap
angles and rates and the rotor azimuth. Each evaluation changes the blades to multiblade
coordinates (heliflight.mbc, with the rotor-speed state as Omega), evaluates the emitted Level 1
right-hand side, and changes the multiblade accelerations back:
    beta_ddot = L q_ddot + 2 Omega L' q_dot + Omega^2 L'' q + Omega_dot L' q,
the differential coning (even N_b; Level 1 has none) a single damped blade. Its periodic trim
is then Level 1's trim exactly, up to the RK4 error of the revolution."""

import numpy as np

from heliflight import mbc
from heliflight.generated.aircraft import aircraft_rhs
from heliflight.model import AIRCRAFT_STATE
from heliflight.periodic_trim import PeriodicModel

_FLAP = ("coning", "longitudinal_flapping", "lateral_flapping")
_START = AIRCRAFT_STATE.index["coning"]
_REST = AIRCRAFT_STATE.names[_START + 6 :]
_OMEGA = AIRCRAFT_STATE.index["rotor_speed"]


def level1_in_blades(n_blades=4) -> PeriodicModel:
    names = (
        AIRCRAFT_STATE.names[:_START]
        + tuple(f"blade_flap_{k}" for k in range(1, n_blades + 1))
        + tuple(f"blade_flap_rate_{k}" for k in range(1, n_blades + 1))
        + ("rotor_azimuth",)
        + _REST
    )
    nb = n_blades
    flap, rate, azimuth = (
        slice(_START, _START + nb),
        slice(_START + nb, _START + 2 * nb),
        _START + 2 * nb,
    )
    rest = slice(azimuth + 1, None)
    coords = mbc.coordinate_names(n_blades)

    def bind(aircraft):
        params = aircraft.params
        omega0 = aircraft.parameter("nominal_rotor_speed")

        def rhs(x, u):
            psi, omega = x[azimuth], x[azimuth + 1 + _REST.index("rotor_speed")]
            l0, l1, l2 = (mbc.inverse_matrix(nb, psi, m) for m in range(3))
            q, q_dot = mbc.to_multiblade(x[flap], psi, x[rate], omega)
            y = np.concatenate([x[:_START], q[:3], q_dot[:3], x[rest]])
            f = np.empty(len(AIRCRAFT_STATE))
            aircraft_rhs(y, u, params, f)
            q_ddot = np.zeros(nb)
            q_ddot[:3] = f[_START + 3 : _START + 6]
            if "differential_coning" in coords:
                d = coords.index("differential_coning")
                q_ddot[d] = -0.5 * omega0 * q_dot[d] - (1.1 * omega0) ** 2 * q[d]
            beta_ddot = l0 @ q_ddot + 2 * omega * l1 @ q_dot + omega**2 * l2 @ q
            beta_ddot += f[_OMEGA] * l1 @ q
            return np.concatenate([f[:_START], x[rate], beta_ddot, [omega], f[_START + 6 :]])

        return rhs

    assert len(names) == len(AIRCRAFT_STATE) - 6 + 2 * nb + 1
    return PeriodicModel(f"level1_in_{n_blades}_blades", names, bind)
