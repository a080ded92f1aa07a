<?xml version="1.0" encoding="UTF-8"?>
<!-- A Waterpaint painting: JSON inside, saved as .wpaint. Installed to share/mime/packages/. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-waterpaint">
    <comment>Waterpaint painting</comment>
    <sub-class-of type="application/json"/>
    <icon name="waterpaint"/>
    <glob pattern="*.wpaint"/>
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;waterpaint&quot;" offset="0:64"/>
    </magic>
  </mime-type>
</mime-info>
