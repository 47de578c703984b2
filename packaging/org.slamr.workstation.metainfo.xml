<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of SLAM-R Workstation; `appstreamcli validate` checks it (ctest appstream_validate). -->
<component type="desktop-application">
  <id>org.slamr.workstation</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>SLAM-R Workstation</name>
  <name xml:lang="es">Estación SLAM-R</name>
  <summary>Map a building with a mobile robot, a laser and RFID tags</summary>
  <summary xml:lang="es">Cartografíe un edificio con un robot móvil, un láser y etiquetas RFID</summary>
  <description>
    <p>
      An operator drives a Pioneer robot, watches an occupancy-grid map grow live from a Hokuyo URG-04LX laser, and
      sees RFID-tagged objects read by an ID-12 reader appear on the map by name.
    </p>
    <p>Features:</p>
    <ul>
      <li>tinySLAM mapping extended with RFID tags as landmarks, and a pose-graph back end for loop closure</li>
      <li>a built-in simulator of the laser, the reader and the base</li>
      <li>crash-safe sessions, replay of CARMEN logs, and exports to PNG, map_server PGM/YAML and TUM trajectories</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.slamr.workstation.desktop</launchable>
  <provides>
    <binary>slamr-workstation</binary>
    <binary>slamr</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-21"/>
  </releases>
</component>
