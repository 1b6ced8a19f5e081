# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 782aed2451c0773e6082aaf36464ac3539fd44d4b377df16f37b08a544cf2c8b
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "782aed2451c0773e6082aaf36464ac3539fd44d4b377df16f37b08a544cf2c8b"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'lag', 'layouts', 'rotor', 'trim',)
