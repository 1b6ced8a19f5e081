# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 1c078de80a7da5bc5dbdeeeba608adeb73dcb81c9cf3db33fde4c68e4eaa824f
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "1c078de80a7da5bc5dbdeeeba608adeb73dcb81c9cf3db33fde4c68e4eaa824f"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'lag', 'layouts', 'rotor', 'trim',)
