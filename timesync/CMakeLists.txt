# ravon::timesync: device clocks onto system time, odometry history, pairing, chrony health.
