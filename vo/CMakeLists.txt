# ravon::vo: frames + odometry in, pose + flow report out. Links only hal, OpenCV and Eigen.
