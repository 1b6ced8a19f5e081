# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: dcfaf77b1750f8d5a32112c8ec34ec8df09ca0e8b278cca6799b74a6c2c0b2a7
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "dcfaf77b1750f8d5a32112c8ec34ec8df09ca0e8b278cca6799b74a6c2c0b2a7"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'lag', 'layouts', 'rotor', 'trim',)
