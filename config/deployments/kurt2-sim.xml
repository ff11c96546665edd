<?xml version="1.0"?>
<!DOCTYPE Deployment SYSTEM "../../dtd/deployment.dtd">
<!-- The robot learns by itself (issue 13): the simulated Kurt2 explores the traversability world
     (kurt2-jni/worlds/traversability.world) with drive-forward, turn and back-off, its ESGM serves
     what it senses (kurt2-esgm), the BehaviourMonitoringModuleESGM records every application into
     the ApplicationSpacesModule 'kurt2', and the learning architecture partitions each behaviour's
     space every 50 applications, extracts the relevant channels, characterises the events and
     stores the affordances. The robot stops exploring after 300 drive-forward applications
     (simulated time, 20 times real time: some four minutes) and serves on until stopped; each
     application is logged with its ground truth to var/kurt2-applications.tsv. -->
<Deployment name="kurt2-sim" logs="../../var/log" registry="127.0.0.1">
  <Description>the simulated Kurt2 learning traversability through its ESGM</Description>
  <Module config="../ApplicationSpacesModuleKurt2.xml"/>
  <Module config="../PartitioningModuleKurt2.xml"/>
  <Module config="../RelevantSensorChannelExtractionModule.xml"/>
  <Module config="../RelevantSensorChannelExtractionModuleCue.xml"/>
  <Module config="../EventCharacterisationModule.xml"/>
  <Module config="../AffordanceRepresentationRepositoryKurt2.xml"/>
  <Module config="../PartitioningControlModuleKurt2.xml"/>
  <Module config="../RelevantSensorChannelExtractionControlModuleBasic.xml"/>
  <Module config="../EventCharacteriserControlModulePrototype.xml"/>
  <Module config="../DataSupplyControl.xml"/>
  <Program id="Kurt2Robot" main="macs.ofai.robot.esgm.Kurt2Robot" ready="port:20571" restarts="0">
    <Arg>--world</Arg>
    <Arg>../../kurt2-jni/worlds/traversability.world</Arg>
    <Arg>--speed</Arg>
    <Arg>20</Arg>
    <Arg>--drives</Arg>
    <Arg>300</Arg>
    <Arg>--log-applications</Arg>
    <Arg>../../var/kurt2-applications.tsv</Arg>
  </Program>
  <Module config="../BehaviourMonitoringModuleESGMKurt2.xml" after="Kurt2Robot"/>
</Deployment>
