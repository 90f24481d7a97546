<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show about Gyrosoft (installed to
     share/metainfo/ by install-desktop-entry.sh; checked with appstreamcli validate). -->
<component type="desktop-application">
  <id>org.gyrosoft.Gyrosoft</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Gyrosoft</name>
  <summary>Calibrate and analyse an accelerometer on a dividing head</summary>
  <summary xml:lang="uk">Калібрування та аналіз акселерометра на ділильній головці</summary>
  <summary xml:lang="ru">Калибровка и анализ акселерометра на делительной головке</summary>
  <developer_name>The Gyrosoft developers</developer_name>
  <description>
    <p>
      Gyrosoft is the lab program for an AT-1104 accelerometer on an ODG-10 optical dividing head,
      read through a 12-bit ADC. It records every sample to a session file as it arrives, shows
      the signals live, and exports them to Excel, text, CSV and MATLAB files.
    </p>
    <p>
      It calibrates the sensor by the factory method, the static characteristic and least
      squares, checks its bandwidth, and analyses its noise: statistics, spectra, correlation
      and the Allan deviation. A simulator of the bench stands in when no hardware is attached.
    </p>
  </description>
  <launchable type="desktop-id">gyrosoft.desktop</launchable>
  <icon type="stock">gyrosoft</icon>
  <provides>
    <binary>gyrosoft</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>accelerometer</keyword>
    <keyword>calibration</keyword>
    <keyword>Allan deviation</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15"/>
  </releases>
</component>
