# Paper Fig. 5d: large round stones close together, fixed to the ground (placed from the seed:
# a jittered triangular lattice, hil_sim/world/src/terrain.cpp).
name: stones
seed: 1
duration_s: 5.0
terrain: {type: stones, stone_spacing_m: 0.30, stone_radius_m: [0.15, 0.25], stone_area_m: 2.0,
          friction: 0.8}
controller: {mode: passive}
