<?xml version="1.0"?>
<!DOCTYPE Deployment SYSTEM "../../dtd/deployment.dtd">
<!-- The lifting deployment across three hosts of a lab network (README "Across hosts"): "learner"
     runs the registry, the ApplicationSpacesModule and the learning modules; "robot" the ESGM
     (here the simulator's lifting session) and the monitor that records it; "planner" runs
     nothing and asks. Edit the three addresses to your hosts' and nothing else: on each host,
     "bin/architecture up config/deployments/lab.xml" with the host's name as its host option
     derives every module's RegistryHost, its TLS parameters (from var/certs/lab/NAME, made by
     bin/architecture certs) and the URLs of the other hosts' modules from this file; the LAModule
     files stay as they are.
     ${host} and ${tls} in a Program's arguments are its host's address and certificate folder. -->
<Deployment name="lab" logs="../../var/log" registry="127.0.0.1">
  <Description>the lifting deployment across hosts: learner, robot, planner (TLS)</Description>
  <Host name="learner" address="10.0.0.2"/>
  <Host name="robot" address="10.0.0.3"/>
  <Host name="planner" address="10.0.0.4"/>
  <Module config="../ApplicationSpacesModuleResume.xml" host="learner"/>
  <Module config="../PartitioningModule.xml" host="learner"/>
  <Module config="../RelevantSensorChannelExtractionModule.xml" host="learner"/>
  <Module config="../RelevantSensorChannelExtractionModuleCue.xml" host="learner"/>
  <Module config="../EventCharacterisationModule.xml" host="learner"/>
  <Module config="../AffordanceRepresentationRepository.xml" host="learner"/>
  <Module config="../PartitioningControlModuleCounterBased.xml" host="learner"/>
  <Module config="../RelevantSensorChannelExtractionControlModuleBasic.xml" host="learner"/>
  <Module config="../EventCharacteriserControlModulePrototype.xml" host="learner"/>
  <Module config="../DataSupplyControl.xml" host="learner"/>
  <Program id="EsgmSimulator" main="macs.ofai.learning.esgm.simulator.EsgmSimulator" host="robot" ready="port:20570">
    <Arg>--host</Arg>
    <Arg>${host}</Arg>
    <Arg>--port</Arg>
    <Arg>20570</Arg>
    <Arg>--outcomes</Arg>
    <Arg>10110010</Arg>
    <Arg>--speed</Arg>
    <Arg>0</Arg>
    <Arg>--tls</Arg>
    <Arg>${tls}</Arg>
  </Program>
  <Module config="../BehaviourMonitoringModuleESGM.xml" host="robot" after="EsgmSimulator"/>
</Deployment>
