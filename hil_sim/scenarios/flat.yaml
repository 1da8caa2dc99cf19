# ANYmal standing on flat ground; the bench holds the joints (passive mode).
name: flat
seed: 1
duration_s: 5.0
terrain: {type: flat, friction: 0.8}
controller: {mode: passive}
