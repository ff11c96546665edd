package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;

import macs.ofai.learning.parameters.Parameter;
import macs.ofai.learning.parameters.ParameterGroup;
import macs.ofai.learning.parameters.ParameterSource;

/**
 * The settings of a {@link NeuralNetworkEventCharacteriser}, by the parameter names a module
 * config uses. Each is declared once below (name, type, default, range, description); the
 * declarations are the config's schema, its reader and its documentation.
 *
 * @param resolution   {@link #RESOLUTION}
 * @param hiddenUnits  {@link #HIDDEN_UNITS}
 * @param epochs       {@link #EPOCHS}
 * @param batchSize    {@link #BATCH_SIZE}
 * @param learningRate {@link #LEARNING_RATE}
 * @param momentum     {@link #MOMENTUM}
 * @param weightDecay  {@link #WEIGHT_DECAY}
 * @param targetLoss   {@link #TARGET_LOSS}
 * @param testFraction {@link #TEST_FRACTION}
 * @param seed         {@link #SEED}
 * @param cueChannels  {@link #CUE_CHANNELS}; empty = from the ChannelExtractor or every numeric channel
 */
public record NeuralNetworkSettings(int resolution, int hiddenUnits, int epochs, int batchSize, double learningRate,
        double momentum, double weightDecay, double targetLoss, double testFraction, long seed,
        List<String> cueChannels) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** {@code Resolution}: points per channel on the relative time axis. */
    public static final Parameter<Integer> RESOLUTION = Parameter.integer("Resolution", 2, RelativeTimeResampler.MAX_POINTS)
            .withDefault(16).description("points per cue channel on the relative time axis");
    /** {@code HiddenUnits}: tanh units in the hidden layer. */
    public static final Parameter<Integer> HIDDEN_UNITS = Parameter.integer("HiddenUnits", 1, 4096)
            .withDefault(8).description("tanh units in the hidden layer");
    /** {@code Epochs}: the most passes over the training sets. */
    public static final Parameter<Integer> EPOCHS = Parameter.integer("Epochs", 1, 1_000_000)
            .withDefault(200).description("the most passes over the training sets");
    /** {@code BatchSize}: sets per gradient step. */
    public static final Parameter<Integer> BATCH_SIZE = Parameter.integer("BatchSize", 1, Integer.MAX_VALUE)
            .withDefault(16).description("TrajectorySets per gradient step");
    /** {@code LearningRate}. */
    public static final Parameter<Double> LEARNING_RATE = Parameter.decimal("LearningRate")
            .within(v -> v > 0 && Double.isFinite(v), "(0, ∞)").withDefault(0.05).description("gradient step size");
    /** {@code Momentum}. */
    public static final Parameter<Double> MOMENTUM = Parameter.decimal("Momentum")
            .within(v -> v >= 0 && v < 1, "[0, 1)").withDefault(0.9).description("momentum of the gradient steps");
    /** {@code WeightDecay}: L2 penalty on the weights. */
    public static final Parameter<Double> WEIGHT_DECAY = Parameter.decimal("WeightDecay")
            .within(v -> v >= 0 && Double.isFinite(v), "[0, ∞)").withDefault(1e-4).description("L2 penalty on the weights");
    /** {@code TargetLoss}: training stops below this cross-entropy. */
    public static final Parameter<Double> TARGET_LOSS = Parameter.decimal("TargetLoss")
            .within(v -> v >= 0 && Double.isFinite(v), "[0, ∞)").withDefault(0.01).description("training stops below this cross-entropy");
    /** {@code TestFraction}: the share of each partition's sets held out. */
    public static final Parameter<Double> TEST_FRACTION = Parameter.decimal("TestFraction")
            .within(v -> v >= 0 && v < 1, "[0, 1)").withDefault(0.25)
            .description("share of each partition's TrajectorySets held out for testing");
    /** {@code Seed}: of the initial weights and the shuffling. */
    public static final Parameter<Long> SEED = Parameter.longInteger("Seed").withDefault(1L)
            .description("seed of the initial weights and the shuffling");
    /** {@code CueChannels}: the input channels. */
    public static final Parameter<List<String>> CUE_CHANNELS = Parameter.list("CueChannels")
            .absentMeans("the CUE ChannelExtractor's, else every numeric channel")
            .description("the cue channels the network reads");

    /** The parameters of the NeuralNetworkEventCharacteriser. */
    public static final ParameterGroup PARAMETERS = ParameterGroup.of("NeuralNetworkEventCharacteriser", RESOLUTION,
            HIDDEN_UNITS, EPOCHS, BATCH_SIZE, LEARNING_RATE, MOMENTUM, WEIGHT_DECAY, TARGET_LOSS, TEST_FRACTION, SEED,
            CUE_CHANNELS);

    /** Every setting at its default. */
    public static final NeuralNetworkSettings DEFAULT = from(ParameterSource.of(Map.of()));

    /** @throws IllegalArgumentException naming the parameter that is out of range */
    public NeuralNetworkSettings {
        RESOLUTION.require(resolution);
        HIDDEN_UNITS.require(hiddenUnits);
        EPOCHS.require(epochs);
        BATCH_SIZE.require(batchSize);
        LEARNING_RATE.require(learningRate);
        MOMENTUM.require(momentum);
        WEIGHT_DECAY.require(weightDecay);
        TARGET_LOSS.require(targetLoss);
        TEST_FRACTION.require(testFraction);
        cueChannels = List.copyOf(new TreeSet<>(cueChannels));
        for (String c : cueChannels) {
            if (c.isBlank()) {
                throw new IllegalArgumentException("parameter CueChannels: a blank channel ID");
            }
        }
    }

    /**
     * Returns the settings {@code source} gives, the defaults for the rest.
     *
     * @throws IllegalArgumentException from the source, naming a parameter that is malformed or out
     *         of range
     */
    public static NeuralNetworkSettings from(ParameterSource source) {
        List<String> cues = CUE_CHANNELS.find(source).orElse(List.of());
        return new NeuralNetworkSettings(RESOLUTION.get(source), HIDDEN_UNITS.get(source), EPOCHS.get(source),
                BATCH_SIZE.get(source), LEARNING_RATE.get(source), MOMENTUM.get(source), WEIGHT_DECAY.get(source),
                TARGET_LOSS.get(source), TEST_FRACTION.get(source), SEED.get(source), cues);
    }

    /** Returns these settings with other cue channels. */
    public NeuralNetworkSettings withCueChannels(List<String> channels) {
        return new NeuralNetworkSettings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                targetLoss, testFraction, seed, channels);
    }

    /** Returns these settings with another seed. */
    public NeuralNetworkSettings withSeed(long newSeed) {
        return new NeuralNetworkSettings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                targetLoss, testFraction, newSeed, cueChannels);
    }

    /** Returns these settings with another share of held-out sets. */
    public NeuralNetworkSettings withTestFraction(double fraction) {
        return new NeuralNetworkSettings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                targetLoss, fraction, seed, cueChannels);
    }

    MultilayerPerceptron.Training training() {
        return new MultilayerPerceptron.Training(epochs, batchSize, learningRate, momentum, weightDecay, targetLoss, seed);
    }
}
