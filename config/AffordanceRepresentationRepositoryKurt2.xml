<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- The Affordance Representation Repository of the robot (config/deployments/kurt2-sim.xml), stored
     in ../var/affordanceRepositoryKurt2. -->
<LAModule>
  <Type>macs.ofai.learning.modules.repository.AffordanceRepresentationRepository</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>AffordanceRepresentationRepository</ID>
  <Parameters>
    <Parameter name="RepositoryLocation">../var/affordanceRepositoryKurt2</Parameter>
  </Parameters>
</LAModule>
