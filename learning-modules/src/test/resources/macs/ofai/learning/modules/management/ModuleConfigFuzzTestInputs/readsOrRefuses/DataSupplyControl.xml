<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1, 4.2: transfers what was learned into the Affordance Representation Repository. -->
<LAModule>
  <Type>macs.ofai.learning.modules.learningcontrol.DataSupplyControl</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>DataSupplyControlModule</ID>
  <Parameters>
    <Parameter name="UpdateInterval">1</Parameter>
    <Parameter name="ApplicationSpacesModuleInterface">//127.0.0.1/ApplicationSpacesModule</Parameter>
    <Parameter name="AffordanceRepresentationRepositoryInterface">//127.0.0.1/AffordanceRepresentationRepository</Parameter>
  </Parameters>
</LAModule>
