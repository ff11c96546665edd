<?xml version="1.0"?>
<!DOCTYPE Deployment SYSTEM "../../dtd/deployment.dtd">
<!-- The full learning architecture of spec figure 2 on this machine: the ApplicationSpacesModule
     'learned' stored in var/applicationSpacesModules/learned (new and empty the first time, the
     stored one every time after), the partitioning, channel extraction
     and event characterisation modules with their control modules, and the Affordance
     Representation Repository. Feed it with bin/architecture add <space> <folder>. -->
<Deployment name="learning" logs="../../var/log" registry="127.0.0.1">
  <Description>learning architecture, ApplicationSpacesModule 'learned' (empty the first time)</Description>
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
</Deployment>
