# Thesis section 6.4.3 (Figs. 6.9-6.12): the vertical model rocket with the same 4.3 m/s at 6 m but a
# unstable boundary layer with Obukhov length L = -75 m.
extends: model-rocket.yaml
name: thesis model rocket, unstable ABL, L = -75 m
environment:
  wind:
    stability: unstable
    obukhov_length: -75 m
