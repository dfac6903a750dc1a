# ravon::can: see issue; filled in by its driver.
