# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 3755a715e11adbf7e15f154b9b8eec0e77f137a403fdd39dbface3a38d8932fd
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "3755a715e11adbf7e15f154b9b8eec0e77f137a403fdd39dbface3a38d8932fd"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'lag', 'layouts', 'rotor', 'trim',)
