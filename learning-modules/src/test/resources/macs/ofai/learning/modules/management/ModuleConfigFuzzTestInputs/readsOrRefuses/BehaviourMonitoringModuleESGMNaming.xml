<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- As BehaviourMonitoringModuleESGM.xml, but finds the ESGM by its name in a CORBA naming service
     (e.g. JacORB's org.jacorb.naming.NameServer or omniNames on port 2809); the simulator binds itself
     there when given that service's corbaloc URL with its naming-service option (esgm-bridge/README.md). -->
<LAModule>
  <Type>macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>BehaviourMonitoringModule</ID>
  <Parameters>
    <Parameter name="NamingService">corbaloc::127.0.0.1:2809/NameService</Parameter>
    <Parameter name="ESGMName">ESGM</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="PreApplicationLength">300</Parameter>
    <Parameter name="PostApplicationLength">300</Parameter>
  </Parameters>
</LAModule>
