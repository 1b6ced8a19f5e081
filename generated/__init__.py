# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 1f15ab9c830fd1b11144455a080377d7c0f784ac8febb91610d8b2a64b1a5097
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "1f15ab9c830fd1b11144455a080377d7c0f784ac8febb91610d8b2a64b1a5097"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
