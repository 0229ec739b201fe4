# superion target model, written by `superion-recognition-data models` (do not edit by hand)
id: amphora
name: Amphora lying on its side (surface of revolution)
file: amphora.ply
diameter_m: 0.509
symmetry: revolution
symmetry_axis: [1, 0, 0]
up_axis: [0, 0, 1]
surface: closed
sample_spacing_m: 0.005
T_model_grasp: [1, 0, 0, 0.22,
                0, -1, 0, 0,
                0, 0, -1, 0,
                0, 0, 0, 1]
