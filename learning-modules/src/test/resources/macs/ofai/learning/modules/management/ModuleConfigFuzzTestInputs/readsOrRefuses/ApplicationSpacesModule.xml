<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.3.1: reads the demo ApplicationSpacesModule, writes it to demo_new on stop (and each added TrajectorySet at once). Paths are relative to this file. -->
<LAModule>
  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>ApplicationSpacesModule</ID>
  <Parameters>
    <Parameter name="ModuleLocationReader">../demo/applicationSpacesModules/demo</Parameter>
    <Parameter name="MediatypeReader">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleReaderPackage">DEFAULT</Parameter>
    <Parameter name="ModuleLocationWriter">../demo/applicationSpacesModules/demo_new</Parameter>
    <Parameter name="MediatypeWriter">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleWriterPackage">DEFAULT</Parameter>
  </Parameters>
</LAModule>
