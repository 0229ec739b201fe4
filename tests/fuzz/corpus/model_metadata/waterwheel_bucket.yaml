# superion target model, written by `superion-recognition-data models` (do not edit by hand)
id: waterwheel_bucket
name: Waterwheel bucket (tapered open box, tall back wall)
file: waterwheel_bucket.ply
diameter_m: 0.399
symmetry: none
up_axis: [0, 0, 1]
surface: closed
sample_spacing_m: 0.005
T_model_grasp: [1, 0, 0, 0.144000006,
                0, -1, 0, 0,
                0, 0, -1, 0.219999999,
                0, 0, 0, 1]
