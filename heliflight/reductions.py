"""Names the command line lists without loading the model (kept free of imports: importing the
model imports numba and the emitted modules): the 8-state reductions that heliflight.linearize
offers, and what a study (heliflight.study) computes."""

REDUCTIONS = {
    "padfield": "Padfield's 8-state model (his Helisim tables, App. 4B): the rigid body with the "
    "rotor quasi-steady without the hub's angular acceleration and the inflow forced by the "
    "thrust alone (uniform momentum inflow and Coleman's wake-skew harmonic), the padfield variant",
    "full": "the whole model's rotor, Pitt-Peters inflow, drivetrain and actuators eliminated "
    "quasi-statically from the exact Jacobian of the full model",
}
DEFAULT_REDUCTION = "padfield"

# What heliflight.study.sweep can compute at each point (its ``outputs``).
STUDY_OUTPUTS = ("trim", "derivatives", "modes")
