<?xml version="1.0" encoding="UTF-8"?>
<!-- Mensura's file types for the desktop's file managers (shared-mime-info). Installed to
     /usr/share/mime/packages; dpkg's trigger of shared-mime-info updates the database. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mensura-design">
    <comment>Mensura body design</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="org.mensura.Mensura"/>
    <glob pattern="*.mensura-design.json" weight="60"/>
    <magic priority="60">
      <match type="string" value="&quot;mensura-design&quot;" offset="0:256"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-mensura-model">
    <comment>Mensura shape model</comment>
    <generic-icon name="org.mensura.Mensura"/>
    <glob pattern="*.mensura-model"/>
    <magic priority="60">
      <match type="string" value="MENSMDL\x1a" offset="0"/>
    </magic>
  </mime-type>
</mime-info>
