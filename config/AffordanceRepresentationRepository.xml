<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 4.2, 5.1.5 (our specification): the Affordance Representation Repository, an SQLite database
     ../var/affordanceRepository/affordances.sqlite (relative to this file; a store of the pre-database
     format found in that folder is imported once). For the shared PostgreSQL database instead, replace
     RepositoryLocation by
       <Parameter name="JdbcURL">jdbc:postgresql://dbhost:5432/macs</Parameter>
       <Parameter name="JdbcUser">macs</Parameter>
       <Parameter name="JdbcPasswordFile">/etc/macs/repository.password</Parameter>
     (or the environment's MACS_REPOSITORY_USER and MACS_REPOSITORY_PASSWORD).
     A DSG is doubtful when more than DoubtfulFailureRate of at least DoubtfulMinimumUses reported uses failed. -->
<LAModule>
  <Type>macs.ofai.learning.modules.repository.AffordanceRepresentationRepository</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>AffordanceRepresentationRepository</ID>
  <Parameters>
    <Parameter name="RepositoryLocation">../var/affordanceRepository</Parameter>
    <Parameter name="DoubtfulFailureRate">0.5</Parameter>
    <Parameter name="DoubtfulMinimumUses">10</Parameter>
  </Parameters>
</LAModule>
