# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: a26588926dce3267a79b05f0accf40905f5862301f31e23042b4fa05e99c5e80
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "a26588926dce3267a79b05f0accf40905f5862301f31e23042b4fa05e99c5e80"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'rotor', 'trim',)
