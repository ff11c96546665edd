package macs.ofai.learning.io.eventCharacteriser;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.MultilayerPerceptron;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkModel;
import macs.ofai.learning.characterisation.NeuralNetworkSettings;
import macs.ofai.learning.characterisation.Provenance;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Reads what {@link NeuralNetworkEventCharacteriserWriter} stored (see its format). NeuralNetworkSettings are
 * checked as the constructor checks them, the model's shapes against each other (features =
 * Σ components · resolution = network inputs; outputs = partitions), data types against the
 * registry. Faults name file and line.
 */
public final class NeuralNetworkEventCharacteriserReader implements EventCharacteriserReader {

    @Override
    public Set<Class<? extends EventCharacteriser>> getHandledClasses() {
        return Set.of(NeuralNetworkEventCharacteriser.class);
    }

    @Override
    public EventCharacteriser read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        in.requireChild("Settings");
        NeuralNetworkSettings settings = readSettings(in);
        in.requireChild("Notes");
        List<String> notes = CharacteriserXml.readNotes(in);
        if (!in.nextChild()) {
            if (!notes.isEmpty()) {
                throw in.error("notes without a characterisation");
            }
            return new NeuralNetworkEventCharacteriser(settings);
        }
        if (!in.name().equals("Provenance")) {
            throw in.error("expected <Provenance>, found <" + in.name() + ">");
        }
        Provenance provenance = CharacteriserXml.readProvenance(in);
        in.requireChild("Model");
        int modelLine = in.line();
        NeuralNetworkModel model = readModel(in);
        in.requireEnd();
        try {
            return NeuralNetworkEventCharacteriser.of(settings, provenance, model, notes);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), modelLine, "<Model>: " + e.getMessage());
        }
    }

    private static NeuralNetworkSettings readSettings(XmlInput in) throws StorageException {
        int line = in.line();
        in.requireChild("Resolution");
        int resolution = in.intText();
        in.requireChild("HiddenUnits");
        int hidden = in.intText();
        in.requireChild("Epochs");
        int epochs = in.intText();
        in.requireChild("BatchSize");
        int batch = in.intText();
        in.requireChild("LearningRate");
        double rate = in.doubleText();
        in.requireChild("Momentum");
        double momentum = in.doubleText();
        in.requireChild("WeightDecay");
        double decay = in.doubleText();
        in.requireChild("TargetLoss");
        double target = in.doubleText();
        in.requireChild("TestFraction");
        double testFraction = in.doubleText();
        in.requireChild("Seed");
        long seed = in.longText();
        in.requireChild("CueChannels");
        List<String> cues = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Channel")) {
                throw in.error("expected <Channel> in <CueChannels>, found <" + in.name() + ">");
            }
            cues.add(CharacteriserXml.id(in, "<Channel>", in.text()));
        }
        in.requireEnd();
        try {
            return new NeuralNetworkSettings(resolution, hidden, epochs, batch, rate, momentum, decay, target, testFraction, seed, cues);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), line, "<Settings>: " + e.getMessage());
        }
    }

    private static NeuralNetworkModel readModel(XmlInput in) throws StorageException {
        int line = in.line();
        in.requireChild("Inputs");
        List<String> channels = new ArrayList<>();
        List<String> types = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Channel")) {
                throw in.error("expected <Channel> in <Inputs>, found <" + in.name() + ">");
            }
            String type = in.attribute("type").strip();
            CharacteriserXml.dataType(in, type);
            types.add(type);
            channels.add(CharacteriserXml.id(in, "<Channel>", in.text()));
        }
        in.requireChild("FeatureMean");
        double[] mean = CharacteriserXml.readDoubles(in, -1, MultilayerPerceptron.MAX_PARAMETERS);
        in.requireChild("FeatureScale");
        double[] scale = CharacteriserXml.readDoubles(in, mean.length);
        in.requireChild("Network");
        int inputs = CharacteriserXml.intAttribute(in, "inputs");
        int hidden = CharacteriserXml.intAttribute(in, "hidden");
        int outputs = CharacteriserXml.intAttribute(in, "outputs");
        int networkLine = in.line();
        long parameters = MultilayerPerceptron.parameters(inputs, hidden, outputs);
        if (inputs < 1 || hidden < 1 || outputs < 2 || parameters > MultilayerPerceptron.MAX_PARAMETERS) {
            throw new StorageException(in.file(), networkLine, "<Network> of " + inputs + " inputs, " + hidden
                    + " hidden units and " + outputs + " outputs: not a perceptron of 1 to "
                    + MultilayerPerceptron.MAX_PARAMETERS + " parameters with at least 2 outputs");
        }
        double[] theta = CharacteriserXml.readDoubles(in, -1, parameters);
        MultilayerPerceptron net;
        try {
            net = MultilayerPerceptron.of(inputs, hidden, outputs, theta);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), networkLine, "<Network>: " + e.getMessage());
        }
        in.requireChild("TrainingSize");
        int trainingSize = in.intText();
        in.requireChild("TrainingCorrect");
        int trainingCorrect = in.intText();
        in.requireChild("TestSets");
        List<String> testSets = new ArrayList<>();
        while (in.nextChild()) {
            if (!in.name().equals("Set")) {
                throw in.error("expected <Set> in <TestSets>, found <" + in.name() + ">");
            }
            testSets.add(in.text());
        }
        in.requireChild("TestCorrect");
        int testCorrect = in.intText();
        in.requireChild("TestMajority");
        int testMajority = in.intText();
        in.requireChild("Epochs");
        int epochs = in.intText();
        in.requireChild("TrainingLoss");
        double loss = in.doubleText();
        in.requireEnd();
        try {
            return new NeuralNetworkModel(channels, types, mean, scale, net, trainingSize, trainingCorrect, testSets, testCorrect,
                    testMajority, epochs, loss);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), line, "<Model>: " + e.getMessage());
        }
    }
}
