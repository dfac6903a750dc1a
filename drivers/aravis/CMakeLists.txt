# ravon::aravis: see issue; filled in by its driver.
