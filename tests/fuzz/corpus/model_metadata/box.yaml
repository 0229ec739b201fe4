id: box
name: A box
file: box.ply
diameter_m: 0.23
symmetry: none
up_axis: [0, 0, 1]
surface: closed
sample_spacing_m: 0.005
T_model_grasp: [1, 0, 0, 0,
                0, 1, 0, 0,
                0, 0, 1, 0,
                0, 0, 0, 1]
