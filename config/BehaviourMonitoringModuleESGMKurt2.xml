<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- The BehaviourMonitoringModuleESGM on the robot's ESGM (kurt2-esgm Kurt2Robot, port 20571):
     every application of a behaviour with one second before and after it (the robot rests 1.5 s
     between applications), stored into the ApplicationSpace of its behaviour. -->
<LAModule>
  <Type>macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>BehaviourMonitoringModule</ID>
  <Parameters>
    <Parameter name="ESGM">corbaloc::127.0.0.1:20571/ESGM</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="StartAt">OLDEST</Parameter>
    <Parameter name="PullInterval">20</Parameter>
    <Parameter name="PreApplicationLength">1000</Parameter>
    <Parameter name="PostApplicationLength">1000</Parameter>
  </Parameters>
</LAModule>
