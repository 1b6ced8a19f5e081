# ==================================================================================================
# GENERATED FILE: DO NOT EDIT. Edit derivation/ and run `make generate`;
# `make check-generated` fails when this file and its derivation differ.
# Generator: derivation/generate.py (derivation module (package))
# Derivation sources sha256: 42460e8253dd3788db8078b18e378f5a60f10a5c95c9978626c26069ad226d1b
# sympy 1.14.0
# ==================================================================================================
"""Emitted code; imported by the runtime as heliflight.generated."""

DERIVATION_SHA256 = "42460e8253dd3788db8078b18e378f5a60f10a5c95c9978626c26069ad226d1b"
MODULES = ('aerofoil', 'aircraft', 'atmosphere', 'axes', 'blade_element', 'blade_kinematics', 'blades', 'controls', 'empennage', 'fuselage', 'inflow', 'integrators', 'lag', 'layouts', 'quaternion', 'rotor', 'trim', 'turbulence',)
