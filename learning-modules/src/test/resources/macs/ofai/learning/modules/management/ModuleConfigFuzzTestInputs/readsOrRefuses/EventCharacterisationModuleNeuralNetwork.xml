<?xml version="1.0"?>
<!DOCTYPE LAModule SYSTEM "../dtd/moduleConfig.dtd">
<!-- Spec 3.1: characterises events with a small neural network that predicts the outcome partition from the cue channels (default settings). Use it instead of, or beside, EventCharacterisationModule.xml (point an EventCharacteriserControlModule at its ID). -->
<LAModule>
  <Type>macs.ofai.learning.modules.EventCharacterisationModule</Type>
  <RegistryHost>127.0.0.1</RegistryHost>
  <ID>EventCharacteriserModuleNeuralNetwork</ID>
  <Parameters>
    <Parameter name="EventCharacteriser">macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser</Parameter>
  </Parameters>
</LAModule>
