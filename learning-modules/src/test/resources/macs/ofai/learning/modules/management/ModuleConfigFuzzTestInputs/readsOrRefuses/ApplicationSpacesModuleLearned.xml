<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Continues the module 'learned' (see ApplicationSpacesModuleEmpty.xml): read from and written to the same folder. Paths are relative to this file. -->
<LAModule>
  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>ApplicationSpacesModule</ID>
  <Parameters>
    <Parameter name="ModuleLocationReader">../var/applicationSpacesModules/learned</Parameter>
    <Parameter name="MediatypeReader">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleReaderPackage">DEFAULT</Parameter>
    <Parameter name="ModuleLocationWriter">../var/applicationSpacesModules/learned</Parameter>
    <Parameter name="MediatypeWriter">filesystem</Parameter>
    <Parameter name="ApplicationSpacesModuleWriterPackage">DEFAULT</Parameter>
  </Parameters>
</LAModule>
