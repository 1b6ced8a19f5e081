# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 0892e28be880b3894f3f684b605cd7a51291e6b3da459db85e774a4b3381c41a
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "0892e28be880b3894f3f684b605cd7a51291e6b3da459db85e774a4b3381c41a"
MODULES = ('aerofoil', 'aircraft', 'atmosphere', 'axes', 'blade_element', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
