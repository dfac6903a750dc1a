# ravon::dds: Cyclone DDS transport of odometry, VO poses and status between the vehicle's computers.
