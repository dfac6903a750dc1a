<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/ravon/vo">
      <subject_name>CN=/ravon/vo</subject_name>
      <validity>
        <not_before>2026-12-21T23:50:23</not_before>
        <not_after>2027-12-21T23:50:23</not_after>