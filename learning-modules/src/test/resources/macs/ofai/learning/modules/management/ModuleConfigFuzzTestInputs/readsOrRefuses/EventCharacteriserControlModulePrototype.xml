<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1: characterises the events of a space whenever one of its ChannelExtractors changed. -->
<LAModule>
  <Type>macs.ofai.learning.modules.learningcontrol.EventCharacteriserControlModulePrototype</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>EventCharacteriserControlModule</ID>
  <Parameters>
    <Parameter name="UpdateInterval">1</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="EventCharacterisationModuleInterface">//127.0.0.1/EventCharacteriserModule</Parameter>
  </Parameters>
</LAModule>
