<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- The robot's ApplicationSpacesModule 'kurt2' (config/deployments/kurt2-sim.xml): new and empty,
     stored in ../var/applicationSpacesModules/kurt2 (each TrajectorySet when it arrives, the whole
     module on stop; a later bin/architecture up continues it: ExistingWriterLocation resume); one space per behaviour of the robot (drive-forward, turn, back-off, escape). -->
<LAModule>
  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>ApplicationSpacesModule</ID>
  <Parameters>
    <Parameter name="ID">kurt2</Parameter>
    <Parameter name="ModuleLocationWriter">../var/applicationSpacesModules/kurt2</Parameter>
    <Parameter name="MediatypeWriter">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleWriterPackage">DEFAULT</Parameter>
    <Parameter name="ExistingWriterLocation">resume</Parameter>
  </Parameters>
</LAModule>
