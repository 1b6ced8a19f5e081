# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: d54ae6b490c7ee30e84e64ae9c2354bbb4d0a8f56ea4a1ee1326864cdc1f63ae
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "d54ae6b490c7ee30e84e64ae9c2354bbb4d0a8f56ea4a1ee1326864cdc1f63ae"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'rotor', 'trim',)
