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
    <!-- DISCRIMINATIVE (the default, DESIGN 13): the channels whose pre-application views tell a
         partition's sets from the others. The robot's odometry pose is where it is relative to
         where the driver started, not what lies ahead: never a cue. -->
    <Parameter name="CueMethod">DISCRIMINATIVE</Parameter>
    <Parameter name="IgnoredCueChannels">odometry x, odometry y, odometry theta</Parameter>
  </Parameters>
</LAModule>
