<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.wltcl.wltcl</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>WLTCL</name>
  <summary>Truck compartment localisation with a rotating 2-D LiDAR</summary>
  <description>
    <p>WLTCL scans a loading bay with a rotating 2-D LiDAR, cuts out the parked truck, finds the
    8 corners of its fenced compartment and the loadable space, and hands them to the loading
    robot over Modbus TCP.</p>
  </description>
  <launchable type="desktop-id">wltcl.desktop</launchable>
  <provides><binary>wltcl</binary><binary>wltcl-cli</binary></provides>
  <releases><release version="0.1.0" date="2026-12-12"/></releases>
</component>
