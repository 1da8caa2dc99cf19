# Paper Fig. 5d: large round stones fixed to the ground (placed from the seed).
name: stones
seed: 1
duration_s: 5.0
terrain: {type: stones, stone_count: 14, stone_radius_m: [0.12, 0.25], stone_area_m: 2.0,
          friction: 0.8}
controller: {mode: passive}
