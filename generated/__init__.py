# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: fa5aee794cec2078aae9659b9d105d46f8e26d1a748e40ee8f8d63cf4f2ef146
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "fa5aee794cec2078aae9659b9d105d46f8e26d1a748e40ee8f8d63cf4f2ef146"
MODULES = ('aerofoil', 'aircraft', 'atmosphere', 'axes', 'blade_element', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
