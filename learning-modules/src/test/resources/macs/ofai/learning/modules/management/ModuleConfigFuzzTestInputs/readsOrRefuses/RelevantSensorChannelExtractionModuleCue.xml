<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.3.4: the channels relevant for the cues (pre-application phase of each partition). -->
<LAModule>
  <Type>macs.ofai.learning.modules.RelevantSensorChannelExtractionModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>RelevantSensorChannelExtractionModuleCue</ID>
  <Parameters>
    <Parameter name="Type">CUE</Parameter>
    <Parameter name="ChannelExtractor">macs.ofai.learning.channelExtraction.GraphChannelExtractor</Parameter>
  </Parameters>
</LAModule>
