<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- A new, empty ApplicationSpacesModule 'learned', stored in ../var/applicationSpacesModules/learned (each TrajectorySet when it arrives, the whole module on stop). Started again after a kill it recovers what was acknowledged. Paths are relative to this file. -->
<LAModule>
  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>ApplicationSpacesModule</ID>
  <Parameters>
    <Parameter name="ID">learned</Parameter>
    <Parameter name="ModuleLocationWriter">../var/applicationSpacesModules/learned</Parameter>
    <Parameter name="MediatypeWriter">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleWriterPackage">DEFAULT</Parameter>
  </Parameters>
</LAModule>
