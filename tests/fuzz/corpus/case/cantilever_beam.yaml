# Slender steel cantilever, 1 m, 10 × 20 mm (h vertical), 20 elements. Euler–Bernoulli:
# f_n = (β_n L)² / (2π L²) · √(EI/ρA); first weak-axis (y) mode 8.35 Hz, strong-axis (z)
# 16.70 Hz.
title: Steel cantilever beam

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  flat: {shape: rectangle, b: 0.010, h: 0.020}
nodes:
  root: [0, 0, 0]
  tip: [1.0, 0, 0]
members:
  - {from: root, to: tip, section: flat, material: steel, elements: 20, up: [0, 0, 1]}
supports:
  - {nodes: [root], fix: all}
analyses:
  - {type: modal, modes: 8}
  - {type: modal, name: band, band_hz: [0, 200]}
