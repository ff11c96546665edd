<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1/4.1: the BehaviourMonitoringModule for an ESGM (esgm-bridge). Pulls the ESGM's streams
     (here the ESGM simulator's default address), from the oldest frame it still holds, cuts every
     behaviour application with 300 ms before and after it (the simulator's lifting session leaves
     800 ms between applications; choose what suits the robot), and stores each TrajectorySet into the ApplicationSpace of its behaviour in the
     ApplicationSpacesModule. Every parameter is optional; see esgm-bridge/README.md. -->
<LAModule>
  <Type>macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>BehaviourMonitoringModule</ID>
  <Parameters>
    <Parameter name="ESGM">corbaloc::127.0.0.1:20570/ESGM</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="BehaviourStateStream">behaviour state</Parameter>
    <Parameter name="Streams">ALL</Parameter>
    <Parameter name="StartAt">OLDEST</Parameter>
    <Parameter name="PullInterval">50</Parameter>
    <Parameter name="PreApplicationLength">300</Parameter>
    <Parameter name="PostApplicationLength">300</Parameter>
    <Parameter name="MaximumApplicationLength">60000</Parameter>
    <Parameter name="ConnectTimeout">2000</Parameter>
    <Parameter name="ReplyTimeout">2000</Parameter>
    <Parameter name="ReconnectDelay">100</Parameter>
    <Parameter name="MaximumReconnectDelay">5000</Parameter>
  </Parameters>
</LAModule>
