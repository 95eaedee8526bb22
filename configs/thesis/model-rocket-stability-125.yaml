# Thesis section 6.4.3 (Figs. 6.9-6.12): the vertical model rocket with the same 4.3 m/s at 6 m but a
# stable boundary layer with Obukhov length L = 125 m.
extends: model-rocket.yaml
name: thesis model rocket, stable ABL, L = 125 m
environment:
  wind:
    stability: stable
    obukhov_length: 125 m
