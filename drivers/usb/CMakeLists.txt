# ravon::usb: see issue; filled in by its driver.
