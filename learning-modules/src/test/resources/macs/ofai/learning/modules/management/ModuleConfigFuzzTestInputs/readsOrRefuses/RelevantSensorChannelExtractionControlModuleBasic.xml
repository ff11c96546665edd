<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1: extracts relevant channels (outcome and cue) whenever a space's Partitioner changed. -->
<LAModule>
  <Type>macs.ofai.learning.modules.learningcontrol.RelevantSensorChannelExtractionControlModuleBasic</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>RelevantSensorExtractionControlModule</ID>
  <Parameters>
    <Parameter name="UpdateInterval">1</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="RelevantSensorChannelExtractionModuleInterface">//127.0.0.1/RelevantSensorChannelExtractionModule //127.0.0.1/RelevantSensorChannelExtractionModuleCue</Parameter>
  </Parameters>
</LAModule>
