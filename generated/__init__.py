# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 5eb83bdf0a05bc2b660a5a4022236c43300f09acd69df118dc18af11952d55b6
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "5eb83bdf0a05bc2b660a5a4022236c43300f09acd69df118dc18af11952d55b6"
MODULES = ('aerofoil', 'aircraft', 'atmosphere', 'axes', 'blade_element', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
