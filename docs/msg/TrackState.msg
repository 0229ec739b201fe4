# Target detection and tracking state of the AUV camera (DAT), one per processed frame.
uint8 MODE_DETECT=0
uint8 MODE_TRACK=1
uint8 MODE_LOST=2
uint8 MODE_HOLD=3              # box predicted, target not seen on this frame (a cover), bounded

std_msgs/Header header        # stamp: the stamp of the frame this was computed on
uint8 mode                    # MODE_*
ImagePoint[4] corners         # ROI corners, TL, TR, BR, BL
ImageBox box                  # upright box of the target, clipped to the image: the bounding box of the corners, or, tracked turned, of the ellipse inscribed in them
uint32 image_width
uint32 image_height
uint32 inliers                # homography inliers of the last detection
uint32 matches                # ratio-test matches of the last detection
float32 phog_distance         # chi-square distance between model and current ROI PHOG
float32 tracker_confidence    # tracker's own confidence, 0..1 (NaN: none)
float32 processing_time_ms
