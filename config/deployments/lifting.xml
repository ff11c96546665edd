<?xml version="1.0"?>
<!DOCTYPE Deployment SYSTEM "../../dtd/deployment.dtd">
<!-- The learning architecture fed by perception: the ESGM simulator plays a scripted lifting
     session (spec 4.1; objects that can or cannot be lifted, with cues that predict it), the
     BehaviourMonitoringModuleESGM records every application of "lift" as a TrajectorySet, and the
     learning finds the partitions and stores the affordances. -->
<Deployment name="lifting" logs="../../var/log" registry="127.0.0.1">
  <Description>learning architecture with the ESGM monitor and the ESGM simulator's lifting session</Description>
  <Module config="../ApplicationSpacesModuleResume.xml"/>
  <Module config="../PartitioningModule.xml"/>
  <Module config="../RelevantSensorChannelExtractionModule.xml"/>
  <Module config="../RelevantSensorChannelExtractionModuleCue.xml"/>
  <Module config="../EventCharacterisationModule.xml"/>
  <Module config="../AffordanceRepresentationRepository.xml"/>
  <Module config="../PartitioningControlModuleCounterBased.xml"/>
  <Module config="../RelevantSensorChannelExtractionControlModuleBasic.xml"/>
  <Module config="../EventCharacteriserControlModulePrototype.xml"/>
  <Module config="../DataSupplyControl.xml"/>
  <Program id="EsgmSimulator" main="macs.ofai.learning.esgm.simulator.EsgmSimulator" ready="port:20570">
    <Arg>--outcomes</Arg>
    <Arg>10110010</Arg>
  </Program>
  <Module config="../BehaviourMonitoringModuleESGM.xml" after="EsgmSimulator"/>
</Deployment>
