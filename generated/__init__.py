# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: c83d94bad3bc467552d3144622c824759b48968a7f5c36180014a38b02e3aa9a
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "c83d94bad3bc467552d3144622c824759b48968a7f5c36180014a38b02e3aa9a"
MODULES = ('aircraft', 'atmosphere', 'axes', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'rotor', 'trim',)
