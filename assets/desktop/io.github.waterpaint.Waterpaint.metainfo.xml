<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show. Installed to share/metainfo/. -->
<component type="desktop-application">
  <id>io.github.waterpaint.Waterpaint</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Waterpaint</name>
  <summary>Paint with drops of water that stay editable</summary>
  <description>
    <p>
      Water artists lay drops of water on a smooth, non-absorbent sheet to make pictures, and
      a photo of the result can never be changed again. Waterpaint simulates the water instead:
      drops bead, join when they touch and split when they are pulled apart, so a painting
      stays editable forever.
    </p>
    <ul>
      <li>Paint, push and erase water with a mouse or on a touchscreen</li>
      <li>Tune the method's distances and stiffness live, and re-flow a painting under them</li>
      <li>Start from a picture: its outlines become rows of drops</li>
      <li>Save and reopen a painting exactly as it was; export a PNG</li>
      <li>Replay how a painting was made, and export it as a time-lapse video</li>
    </ul>
  </description>
  <launchable type="desktop-id">waterpaint.desktop</launchable>
  <provides>
    <binary>waterpaint</binary>
    <binary>waterpaint-cli</binary>
    <mediatype>application/x-waterpaint</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>2DGraphics</category>
  </categories>
  <keywords>
    <keyword>water</keyword>
    <keyword>drop</keyword>
    <keyword>painting</keyword>
    <keyword>simulation</keyword>
  </keywords>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
    <control>touch</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-23"/>
  </releases>
</component>
