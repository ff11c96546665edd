<?xml version="1.0" encoding="UTF-8"?>
<EventCharacteriser class="macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser">
  <Settings>
    <Resolution>16</Resolution>
    <HiddenUnits>8</HiddenUnits>
    <Epochs>200</Epochs>
    <BatchSize>16</BatchSize>
    <LearningRate>0.05</LearningRate>
    <Momentum>0.9</Momentum>
    <WeightDecay>1.0E-4</WeightDecay>
    <TargetLoss>0.01</TargetLoss>
    <TestFraction>0.25</TestFraction>
    <Seed>1</Seed>
    <CueChannels/>
  </Settings>
  <Notes/>
</EventCharacteriser>
