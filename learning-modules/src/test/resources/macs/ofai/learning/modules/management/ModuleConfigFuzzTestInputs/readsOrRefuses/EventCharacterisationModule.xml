<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1: characterises cue and outcome events with trajectory prototypes. -->
<LAModule>
  <Type>macs.ofai.learning.modules.EventCharacterisationModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>EventCharacteriserModule</ID>
  <Parameters>
    <Parameter name="EventCharacteriser">macs.ofai.learning.characterisation.PrototypeEventCharacteriser</Parameter>
  </Parameters>
</LAModule>
