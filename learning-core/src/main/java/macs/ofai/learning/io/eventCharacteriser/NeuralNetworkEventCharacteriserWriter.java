package macs.ofai.learning.io.eventCharacteriser;

import java.io.IOException;
import java.util.Set;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.MultilayerPerceptron;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkModel;
import macs.ofai.learning.characterisation.NeuralNetworkSettings;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * Stores a {@link NeuralNetworkEventCharacteriser} (spec 2.3) as the content of
 * {@code <EventCharacteriser class="macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser">}:
 * <pre>{@code
 * <Settings>
 *   <Resolution>16</Resolution><HiddenUnits>8</HiddenUnits><Epochs>200</Epochs><BatchSize>16</BatchSize>
 *   <LearningRate>0.05</LearningRate><Momentum>0.9</Momentum><WeightDecay>1.0E-4</WeightDecay>
 *   <TargetLoss>0.01</TargetLoss><TestFraction>0.25</TestFraction><Seed>1</Seed>
 *   <CueChannels><Channel>Cue</Channel></CueChannels>
 * </Settings>
 * <Notes>…</Notes>
 * <Provenance>…</Provenance>                          (with <Model>, absent before training)
 * <Model>
 *   <Inputs><Channel type="java.lang.Double">Cue</Channel></Inputs>
 *   <FeatureMean>…</FeatureMean><FeatureScale>…</FeatureScale>
 *   <Network inputs="16" hidden="8" outputs="2">W1 b1 W2 b2, space-separated</Network>
 *   <TrainingSize>300</TrainingSize><TrainingCorrect>300</TrainingCorrect>
 *   <TestSets><Set>ts0003</Set>…</TestSets><TestCorrect>97</TestCorrect><TestMajority>50</TestMajority>
 *   <Epochs>41</Epochs><TrainingLoss>0.0099</TrainingLoss>
 * </Model>
 * }</pre>
 * Doubles are written in the shortest form that reads back to the same value, so a network read
 * back predicts exactly what the stored one did. Read back by {@link NeuralNetworkEventCharacteriserReader}.
 */
public final class NeuralNetworkEventCharacteriserWriter implements EventCharacteriserWriter {

    @Override
    public Set<Class<? extends EventCharacteriser>> getHandledClasses() {
        return Set.of(NeuralNetworkEventCharacteriser.class);
    }

    @Override
    public void write(EventCharacteriser object, XmlOutput out) throws IOException {
        NeuralNetworkEventCharacteriser c = (NeuralNetworkEventCharacteriser) object;
        NeuralNetworkSettings s = c.getSettings();
        out.start("Settings");
        out.element("Resolution", s.resolution());
        out.element("HiddenUnits", s.hiddenUnits());
        out.element("Epochs", s.epochs());
        out.element("BatchSize", s.batchSize());
        out.element("LearningRate", s.learningRate());
        out.element("Momentum", s.momentum());
        out.element("WeightDecay", s.weightDecay());
        out.element("TargetLoss", s.targetLoss());
        out.element("TestFraction", s.testFraction());
        out.element("Seed", s.seed());
        out.start("CueChannels");
        for (String ch : s.cueChannels()) {
            out.element("Channel", ch);
        }
        out.end();
        out.end();
        CharacteriserXml.writeNotes(c.getNotes(), out);
        if (!c.isCharacterised()) {
            return;
        }
        CharacteriserXml.writeProvenance(c.getProvenance(), out);
        NeuralNetworkModel m = c.getModel();
        out.start("Model");
        out.start("Inputs");
        for (int i = 0; i < m.inputChannels().size(); i++) {
            out.start("Channel").attribute("type", m.inputTypes().get(i)).text(m.inputChannels().get(i)).end();
        }
        out.end();
        CharacteriserXml.writeDoubles("FeatureMean", m.featureMean(), out);
        CharacteriserXml.writeDoubles("FeatureScale", m.featureScale(), out);
        MultilayerPerceptron net = m.network();
        StringBuilder b = new StringBuilder();
        double[] theta = net.getParameters();
        for (int i = 0; i < theta.length; i++) {
            if (i > 0) {
                b.append(' ');
            }
            b.append(theta[i]);
        }
        out.start("Network").attribute("inputs", Integer.toString(net.getInputs()))
                .attribute("hidden", Integer.toString(net.getHidden()))
                .attribute("outputs", Integer.toString(net.getOutputs())).text(b.toString()).end();
        out.element("TrainingSize", m.trainingSize());
        out.element("TrainingCorrect", m.trainingCorrect());
        out.start("TestSets");
        for (String id : m.testSetIDs()) {
            out.element("Set", id);
        }
        out.end();
        out.element("TestCorrect", m.testCorrect());
        out.element("TestMajority", m.testMajority());
        out.element("Epochs", m.epochs());
        out.element("TrainingLoss", m.trainingLoss());
        out.end();
    }
}
