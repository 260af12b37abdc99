<?xml version="1.0" encoding="UTF-8"?>
<!-- before -->
<?kage-studio layout="wide"?>
<scene name="S">
    <!-- inside -->
    <entity name="A"/>
</scene>
<!-- after the root:
 two lines -->
<?xml-stylesheet href="scene.css"?>
<!---->
