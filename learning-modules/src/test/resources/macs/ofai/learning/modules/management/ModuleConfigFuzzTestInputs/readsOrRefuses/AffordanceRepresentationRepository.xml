<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 4.2 (our specification): the Affordance Representation Repository, stored in ../var/affordanceRepository (relative to this file). -->
<LAModule>
  <Type>macs.ofai.learning.modules.repository.AffordanceRepresentationRepository</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>AffordanceRepresentationRepository</ID>
  <Parameters>
    <Parameter name="RepositoryLocation">../var/affordanceRepository</Parameter>
  </Parameters>
</LAModule>
