package macs.ofai.learning.characterisation;

import java.io.InvalidObjectException;
import java.io.Serial;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

import macs.ofai.learning.data.internal.ChunkedArray;

/**
 * What a {@link NeuralNetworkEventCharacteriser}'s training learned, and how well it does.
 * Immutable: the network is copied in and out.
 *
 * @param inputChannels   the cue channels, in ID order
 * @param inputTypes      the canonical name of each one's data type
 * @param featureMean     the training mean of each feature (channel, component, point order)
 * @param featureScale    the training standard deviation of each feature (1 where it was 0)
 * @param network         the trained network
 * @param trainingSize    the number of training sets
 * @param trainingCorrect how many of them the network puts in their partition
 * @param testSetIDs      the held-out sets, in ID order
 * @param testCorrect     how many of them the network puts in their partition
 * @param testMajority    the size of the largest partition among the held-out sets
 * @param epochs          the passes training made
 * @param trainingLoss    the training cross-entropy after them
 */
public record NeuralNetworkModel(List<String> inputChannels, List<String> inputTypes, double[] featureMean,
        double[] featureScale, MultilayerPerceptron network, int trainingSize, int trainingCorrect,
        List<String> testSetIDs, int testCorrect, int testMajority, int epochs, double trainingLoss)
        implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** @throws IllegalArgumentException if the parts do not fit each other */
    public NeuralNetworkModel {
        inputChannels = List.copyOf(inputChannels);
        inputTypes = List.copyOf(inputTypes);
        featureMean = featureMean.clone();
        featureScale = featureScale.clone();
        testSetIDs = List.copyOf(testSetIDs);
        Objects.requireNonNull(network, "network");
        network = copy(network); // the model is immutable: training the caller's network must not change it
        if (inputChannels.isEmpty() || inputChannels.size() != inputTypes.size()) {
            throw new IllegalArgumentException("model: " + inputChannels.size() + " input channels, "
                    + inputTypes.size() + " types");
        }
        if (featureMean.length != network.getInputs() || featureScale.length != network.getInputs()) {
            throw new IllegalArgumentException("model: " + featureMean.length + " means and " + featureScale.length
                    + " scales for a network of " + network.getInputs() + " inputs");
        }
        for (int i = 0; i < featureMean.length; i++) {
            if (!Double.isFinite(featureMean[i]) || !(featureScale[i] > 0) || !Double.isFinite(featureScale[i])) {
                throw new IllegalArgumentException("model: feature " + i + " has mean " + featureMean[i]
                        + " and scale " + featureScale[i]);
            }
        }
        if (trainingSize < 1 || trainingCorrect < 0 || trainingCorrect > trainingSize || testCorrect < 0
                || testCorrect > testSetIDs.size() || testMajority < 0 || testMajority > testSetIDs.size()
                || (testMajority == 0) != testSetIDs.isEmpty() || epochs < 0 || !(trainingLoss >= 0)) {
            throw new IllegalArgumentException("model: inconsistent counts " + trainingCorrect + "/" + trainingSize
                    + ", " + testCorrect + "/" + testSetIDs.size() + " (majority " + testMajority + "), loss "
                    + trainingLoss);
        }
    }

    private static MultilayerPerceptron copy(MultilayerPerceptron n) {
        return MultilayerPerceptron.of(n.getInputs(), n.getHidden(), n.getOutputs(), n.getParameters());
    }

    /**
     * The serial form: the feature arrays and the test set IDs travel in chunks
     * ({@link ChunkedArray}), so that a stream allocates with the data it carries; read back
     * through the canonical constructor, which checks it as a stored model is checked.
     */
    @Serial
    private Object writeReplace() {
        return new SerialForm(inputChannels, inputTypes, ChunkedArray.of(featureMean), ChunkedArray.of(featureScale),
                network, trainingSize, trainingCorrect, ChunkedArray.of(testSetIDs.toArray(String[]::new)), testCorrect,
                testMajority, epochs, trainingLoss);
    }

    private record SerialForm(List<String> inputChannels, List<String> inputTypes, ChunkedArray featureMean,
            ChunkedArray featureScale, MultilayerPerceptron network, int trainingSize, int trainingCorrect,
            ChunkedArray testSetIDs, int testCorrect, int testMajority, int epochs, double trainingLoss)
            implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        @Serial
        private Object readResolve() throws InvalidObjectException {
            try {
                List<String> tests = new ArrayList<>();
                for (Object o : testSetIDs.get(Object[].class, Integer.MAX_VALUE)) {
                    tests.add((String) Objects.requireNonNull(o, "test set ID"));
                }
                return new NeuralNetworkModel(inputChannels, inputTypes,
                        featureMean.get(double[].class, MultilayerPerceptron.MAX_PARAMETERS),
                        featureScale.get(double[].class, MultilayerPerceptron.MAX_PARAMETERS), network, trainingSize,
                        trainingCorrect, tests, testCorrect, testMajority, epochs, trainingLoss);
            } catch (RuntimeException e) {
                throw new InvalidObjectException("corrupt NeuralNetworkModel: " + e.getMessage());
            }
        }
    }

    /** The trained network itself, not copied: for the characteriser's predictions only. */
    MultilayerPerceptron sharedNetwork() {
        return network;
    }

    /** The feature means, not copied. */
    double[] sharedMean() {
        return featureMean;
    }

    /** The feature scales, not copied. */
    double[] sharedScale() {
        return featureScale;
    }

    /** The trained network (a copy). */
    @Override
    public MultilayerPerceptron network() {
        return copy(network);
    }

    @Override
    public double[] featureMean() {
        return featureMean.clone();
    }

    @Override
    public double[] featureScale() {
        return featureScale.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof NeuralNetworkModel m && inputChannels.equals(m.inputChannels) && inputTypes.equals(m.inputTypes)
                && Arrays.equals(featureMean, m.featureMean) && Arrays.equals(featureScale, m.featureScale)
                && network.equals(m.network) && trainingSize == m.trainingSize
                && trainingCorrect == m.trainingCorrect && testSetIDs.equals(m.testSetIDs)
                && testCorrect == m.testCorrect && testMajority == m.testMajority && epochs == m.epochs
                && Double.compare(trainingLoss, m.trainingLoss) == 0;
    }

    @Override
    public int hashCode() {
        return inputChannels.hashCode() * 31 + network.hashCode();
    }

    @Override
    public String toString() {
        return "NeuralNetworkModel[" + inputChannels + ", " + network + ", test " + testCorrect + "/" + testSetIDs.size() + "]";
    }
}
