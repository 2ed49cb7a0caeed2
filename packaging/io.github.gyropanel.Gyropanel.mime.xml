<?xml version="1.0" encoding="UTF-8"?>
<!-- The IGC flight recorder format (FAI), which shared-mime-info does not know. Installed in
     share/mime/packages/ so that the desktop entry can list it. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-igc">
    <comment>IGC flight recorder track</comment>
    <glob pattern="*.igc"/>
    <glob pattern="*.IGC"/>
  </mime-type>
</mime-info>
