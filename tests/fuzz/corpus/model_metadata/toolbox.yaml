# superion target model, written by `superion-recognition-data models` (do not edit by hand)
id: toolbox
name: Toolbox with a bar handle
file: toolbox.ply
diameter_m: 0.394
symmetry: discrete
symmetry_axis: [0, 0, 1]
symmetry_order: 2
up_axis: [0, 0, 1]
surface: closed
sample_spacing_m: 0.005
T_model_grasp: [1, 0, 0, 0,
                0, -1, 0, 0,
                0, 0, -1, 0.17,
                0, 0, 0, 1]
