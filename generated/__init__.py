# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 6dac1cdc6369bc71f22fbbe2ad5661a4d94ac7b29f19631a73328d74d6592cb2
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "6dac1cdc6369bc71f22fbbe2ad5661a4d94ac7b29f19631a73328d74d6592cb2"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_element', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
