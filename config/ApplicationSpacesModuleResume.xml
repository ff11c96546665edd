<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- The deployments' ApplicationSpacesModule 'learned', stored in ../var/applicationSpacesModules/learned:
     new and empty the first time, the stored module every time after (ExistingWriterLocation resume),
     so that bin/architecture up continues what the last run learned. Each TrajectorySet is on disk
     when acknowledged; started again after a kill it recovers what was acknowledged. For a module
     that must start empty, see ApplicationSpacesModuleEmpty.xml (it refuses to replace a store).
     Paths are relative to this file. -->
<LAModule>
  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>ApplicationSpacesModule</ID>
  <Parameters>
    <Parameter name="ID">learned</Parameter>
    <Parameter name="ModuleLocationWriter">../var/applicationSpacesModules/learned</Parameter>
    <Parameter name="MediatypeWriter">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleWriterPackage">DEFAULT</Parameter>
    <Parameter name="ExistingWriterLocation">resume</Parameter>
  </Parameters>
</LAModule>
