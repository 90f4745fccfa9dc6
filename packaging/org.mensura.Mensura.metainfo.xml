<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.mensura.Mensura</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Mensura</name>
  <summary>Realistic 3D human bodies from anthropometric measurements</summary>
  <developer_name>The Mensura developers</developer_name>@MENSURA_METAINFO_URL@
  <description>
    <p>
      Mensura turns anthropometric measurements (stature, chest, waist, hip, limb lengths,
      girths) into a realistic 3D human body that has exactly those measurements. Drag a
      slider and the body follows at once, then refines itself within a moment.
    </p>
    <p>
      It is made for people who design products that must fit a population: garments, seats,
      protective gear, ergonomic workplaces, game and film characters. It implements the method
      of Wuhrer and Shu, "Estimating 3D Human Shapes from Measurements": a statistical shape
      model learnt from registered bodies, refined by optimisation so that the body can leave
      the training space while staying human.
    </p>
    <ul>
      <li>Measurement sliders with undo and redo, in millimetres, centimetres or inches</li>
      <li>Signed-distance colour maps and per-measurement error overlays on the body</li>
      <li>A built-in population, so it works with nothing to download</li>
      <li>Import of registered scans and of MakeHuman bodies; export to glTF, STL, OBJ and PLY
        in millimetres, centimetres, metres or inches, Y or Z up</li>
      <li>A command-line tool for batch prediction and evaluation</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.mensura.Mensura.desktop</launchable>@MENSURA_METAINFO_SCREENSHOTS@
  <categories>
    <category>Graphics</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>anthropometry</keyword>
    <keyword>ergonomics</keyword>
    <keyword>body</keyword>
  </keywords>
  <provides>
    <binary>mensura</binary>
    <binary>mensura-cli</binary>
    <mediatype>application/x-mensura-design</mediatype>
    <mediatype>application/x-mensura-model</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-13">
      <description>
        <p>First release: designer, command-line tool, built-in population and MakeHuman import.</p>
      </description>
    </release>
  </releases>
</component>
