package macs.ofai.learning.characterisation;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.io.Serializable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.OptionalDouble;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.function.Function;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.internal.ChunkedArray;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Characterises the cue of an ApplicationSpace's events by a neural network that predicts the
 * outcome partition from the pre-application phase (spec 3.1; spec 4.2, "characterisation of the
 * trajectories using neural networks", after D5.3.2 section 4.2.3).
 *
 * <p><b>Inputs.</b> The cue channels are, in this order of precedence: the {@code CueChannels}
 * setting; the union of the relevant channels of a ChannelExtractor of type CUE; every channel of
 * a numeric type ({@link RelativeTimeResampler#isNumeric}). Of these, a channel is skipped (and
 * said in {@link #getNotes()}) where it is missing in, or has no pre-application sample in, some
 * labelled TrajectorySet, and where it is categorical (Index, Action, …) unless the
 * {@code CueChannels} setting named it, which is then an error. Each remaining channel's
 * {@link Part#PRE} part is resampled to {@code Resolution} points ({@link RelativeTimeResampler},
 * every numeric component), and the features are standardised by the training sets' mean and
 * standard deviation (a constant feature is left unscaled: it carries no information and becomes 0).
 *
 * <p><b>Targets.</b> A TrajectorySet's label is its partition, {@link Partitioner#partitionOf};
 * sets where that is −1 take no part. The network has one softmax output per partition of the
 * Partitioner. At least two partitions must have labelled sets.
 *
 * <p><b>Split.</b> Deterministic and stratified: within each partition, its labelled sets in ID
 * order, the set at position i (0, 1, …) is held out for testing iff ⌊(i+1)·f⌋ &gt; ⌊i·f⌋ for
 * f = {@code TestFraction}; so exactly ⌊k·f⌋ of k sets are held out, spread evenly, and the first
 * set always trains. The network is trained on the rest only, so {@link #getTestAccuracy()} is an
 * honest estimate for this very network.
 *
 * <p><b>Training.</b> A {@link MultilayerPerceptron} of {@code HiddenUnits} tanh units, seeded by
 * {@code Seed}, mini-batch gradient descent ({@code BatchSize}, {@code LearningRate},
 * {@code Momentum}, {@code WeightDecay}) for at most {@code Epochs} passes or until the training
 * cross-entropy is below {@code TargetLoss}. Everything is deterministic: the same space, partitioner
 * and settings give the same network bit for bit. Cost: O(epochs · sets · hidden · inputs).
 *
 * <p>Config parameters: see {@link Settings#parse}. Not thread-safe while {@link #characterise}
 * runs; a trained instance may be queried ({@link #predict}) from many threads.
 */
public final class NeuralNetworkEventCharacteriser implements EventCharacteriser {
    @Serial
    private static final long serialVersionUID = 1L;

    /**
     * The settings, by the parameter names a module config uses.
     *
     * @param resolution   {@code Resolution}: points per channel on the relative time axis (default 16)
     * @param hiddenUnits  {@code HiddenUnits}: tanh units in the hidden layer (default 8)
     * @param epochs       {@code Epochs}: the most passes over the training sets (default 200)
     * @param batchSize    {@code BatchSize}: sets per gradient step (default 16)
     * @param learningRate {@code LearningRate} (default 0.05)
     * @param momentum     {@code Momentum}, in [0, 1) (default 0.9)
     * @param weightDecay  {@code WeightDecay}: L2 penalty on the weights (default 10⁻⁴)
     * @param targetLoss   {@code TargetLoss}: training stops below this cross-entropy (default 0.01)
     * @param testFraction {@code TestFraction}: the share of each partition's sets held out, in [0, 1)
     *                     (default 0.25)
     * @param seed         {@code Seed}: of the initial weights and the shuffling (default 1)
     * @param cueChannels  {@code CueChannels}: the input channels, comma-separated in a config; empty
     *                     (default) = from the ChannelExtractor or every numeric channel
     */
    public record Settings(int resolution, int hiddenUnits, int epochs, int batchSize, double learningRate,
            double momentum, double weightDecay, double targetLoss, double testFraction, long seed,
            List<String> cueChannels) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        /** Every setting at its default. */
        public static final Settings DEFAULT = new Settings(16, 8, 200, 16, 0.05, 0.9, 1e-4, 0.01, 0.25, 1L, List.of());

        /** @throws IllegalArgumentException naming the parameter that is out of range */
        public Settings {
            require(resolution >= 2 && resolution <= RelativeTimeResampler.MAX_POINTS, "Resolution", resolution,
                    "2.." + RelativeTimeResampler.MAX_POINTS);
            require(hiddenUnits >= 1 && hiddenUnits <= 4096, "HiddenUnits", hiddenUnits, "1..4096");
            require(epochs >= 1 && epochs <= 1_000_000, "Epochs", epochs, "1..1000000");
            require(batchSize >= 1, "BatchSize", batchSize, ">= 1");
            require(learningRate > 0 && Double.isFinite(learningRate), "LearningRate", learningRate, "> 0");
            require(momentum >= 0 && momentum < 1, "Momentum", momentum, "[0, 1)");
            require(weightDecay >= 0 && Double.isFinite(weightDecay), "WeightDecay", weightDecay, ">= 0");
            require(targetLoss >= 0 && Double.isFinite(targetLoss), "TargetLoss", targetLoss, ">= 0");
            require(testFraction >= 0 && testFraction < 1, "TestFraction", testFraction, "[0, 1)");
            cueChannels = List.copyOf(new TreeSet<>(cueChannels));
            for (String c : cueChannels) {
                if (c.isBlank()) {
                    throw new IllegalArgumentException("parameter CueChannels: a blank channel ID");
                }
            }
        }

        private static void require(boolean ok, String parameter, Object value, String range) {
            if (!ok) {
                throw new IllegalArgumentException("parameter " + parameter + ": " + value + " outside " + range);
            }
        }

        /**
         * Settings from named parameters ({@code parameter.apply("HiddenUnits")}, null where not
         * given, which keeps the default).
         *
         * @throws IllegalArgumentException naming a parameter that is malformed or out of range
         */
        public static Settings parse(Function<String, String> parameter) {
            Settings d = DEFAULT;
            String cues = parameter.apply("CueChannels");
            List<String> cueList = new ArrayList<>();
            if (cues != null) {
                for (String c : cues.split(",")) {
                    if (!c.isBlank()) {
                        cueList.add(c.strip());
                    }
                }
            }
            return new Settings(integer(parameter, "Resolution", d.resolution),
                    integer(parameter, "HiddenUnits", d.hiddenUnits), integer(parameter, "Epochs", d.epochs),
                    integer(parameter, "BatchSize", d.batchSize), real(parameter, "LearningRate", d.learningRate),
                    real(parameter, "Momentum", d.momentum), real(parameter, "WeightDecay", d.weightDecay),
                    real(parameter, "TargetLoss", d.targetLoss), real(parameter, "TestFraction", d.testFraction),
                    longValue(parameter, "Seed", d.seed),
                    cueList);
        }

        private static int integer(Function<String, String> parameter, String name, int dflt) {
            String v = parameter.apply(name);
            if (v == null) {
                return dflt;
            }
            try {
                return macs.ofai.learning.data.PlainNumbers.parseInt(v);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("parameter " + name + ": '" + v + "' is not an integer");
            }
        }

        private static long longValue(Function<String, String> parameter, String name, long dflt) {
            String v = parameter.apply(name);
            if (v == null) {
                return dflt;
            }
            try {
                return macs.ofai.learning.data.PlainNumbers.parseLong(v);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("parameter " + name + ": '" + v + "' is not an integer");
            }
        }

        private static double real(Function<String, String> parameter, String name, double dflt) {
            String v = parameter.apply(name);
            if (v == null) {
                return dflt;
            }
            try {
                return macs.ofai.learning.data.PlainNumbers.parseDouble(v, "parameter " + name);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(e.getMessage());
            }
        }

        /** These settings with other cue channels. */
        public Settings withCueChannels(List<String> channels) {
            return new Settings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                    targetLoss, testFraction, seed, channels);
        }

        /** These settings with another seed. */
        public Settings withSeed(long newSeed) {
            return new Settings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                    targetLoss, testFraction, newSeed, cueChannels);
        }

        /** These settings with another share of held-out sets. */
        public Settings withTestFraction(double fraction) {
            return new Settings(resolution, hiddenUnits, epochs, batchSize, learningRate, momentum, weightDecay,
                    targetLoss, fraction, seed, cueChannels);
        }

        MultilayerPerceptron.Training training() {
            return new MultilayerPerceptron.Training(epochs, batchSize, learningRate, momentum, weightDecay,
                    targetLoss, seed);
        }
    }

    /**
     * What training learned, and how well it does.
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
    public record Model(List<String> inputChannels, List<String> inputTypes, double[] featureMean,
            double[] featureScale, MultilayerPerceptron network, int trainingSize, int trainingCorrect,
            List<String> testSetIDs, int testCorrect, int testMajority, int epochs, double trainingLoss)
            implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        /** @throws IllegalArgumentException if the parts do not fit each other */
        public Model {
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

        /** The serial form: the arrays and the test set IDs travel in chunks ({@link ChunkedArray}). */
        @Serial
        private Object writeReplace() {
            return new ModelSerialForm(inputChannels, inputTypes, ChunkedArray.of(featureMean),
                    ChunkedArray.of(featureScale), network, trainingSize, trainingCorrect,
                    ChunkedArray.of(testSetIDs.toArray(String[]::new)), testCorrect, testMajority, epochs, trainingLoss);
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
            return o instanceof Model m && inputChannels.equals(m.inputChannels) && inputTypes.equals(m.inputTypes)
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
            return "Model[" + inputChannels + ", " + network + ", test " + testCorrect + "/" + testSetIDs.size() + "]";
        }
    }

    private final Settings settings;
    private Provenance provenance;
    private Model model;
    private ArrayList<String> notes = new ArrayList<>();

    /** A characteriser with the default settings. */
    public NeuralNetworkEventCharacteriser() {
        this(Settings.DEFAULT);
    }

    public NeuralNetworkEventCharacteriser(Settings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    /** A characterisation made before (for readers). */
    public static NeuralNetworkEventCharacteriser of(Settings settings, Provenance provenance, Model model,
            List<String> notes) {
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(settings);
        c.provenance = Objects.requireNonNull(provenance, "provenance");
        c.model = Objects.requireNonNull(model, "model");
        checkModel(settings, model, provenance.numberOfPartitions());
        c.notes = new ArrayList<>(notes);
        return c;
    }

    private static void checkModel(Settings settings, Model model, int partitions) {
        int features = 0;
        for (int i = 0; i < model.inputTypes().size(); i++) {
            String name = model.inputTypes().get(i);
            Class<?> type = DataTypeRegistry.getDefault().forName(name).orElseThrow(() -> new IllegalArgumentException(
                    "model: data type '" + name + "' is not registered")).type();
            if (!RelativeTimeResampler.isNumeric(type)) {
                throw new IllegalArgumentException("model: input channel '" + model.inputChannels().get(i)
                        + "' has the categorical type " + name);
            }
            features += RelativeTimeResampler.components(type).size() * settings.resolution();
        }
        if (features != model.network.getInputs()) {
            throw new IllegalArgumentException("model: its channels give " + features + " features at resolution "
                    + settings.resolution() + " but the network has " + model.network.getInputs() + " inputs");
        }
        if (model.network.getOutputs() != partitions) {
            throw new IllegalArgumentException("model: " + model.network.getOutputs() + " outputs for "
                    + partitions + " partitions");
        }
    }

    public Settings getSettings() {
        return settings;
    }

    /**
     * @throws EventCharacterisationException if no cue channel is usable, fewer than two partitions
     *                                        have labelled sets, a channel's type changes between
     *                                        sets, or a value is not finite
     * @throws IllegalStateException          if training diverges (lower the LearningRate)
     */
    @Override
    public void characterise(ApplicationSpace space, Partitioner partitioner, ChannelExtractor channels) {
        Objects.requireNonNull(space, "ApplicationSpace");
        Objects.requireNonNull(partitioner, "Partitioner");
        String where = "ApplicationSpace '" + space.getID() + "'";
        int partitions = partitioner.getNumberOfPartitions();
        if (partitions < 2) {
            throw new EventCharacterisationException(where + ": the Partitioner has " + partitions
                    + " partition(s); predicting the outcome needs at least two");
        }
        ArrayList<String> skipped = new ArrayList<>();
        List<TrajectorySet> labelled = new ArrayList<>();
        List<Integer> labels = new ArrayList<>();
        int unknown = 0;
        for (TrajectorySet s : space.getTrajectorySets()) {
            int p = partitioner.partitionOf(s);
            if (p < 0) {
                unknown++;
            } else if (p >= partitions) {
                throw new EventCharacterisationException(where + ": the Partitioner puts TrajectorySet '" + s.getID()
                        + "' in partition " + p + " of " + partitions);
            } else {
                labelled.add(s);
                labels.add(p);
            }
        }
        if (unknown > 0) {
            skipped.add(unknown + " TrajectorySet(s) in no partition: not used");
        }
        long classes = labels.stream().distinct().count();
        if (classes < 2) {
            throw new EventCharacterisationException(where + ": " + labelled.size() + " TrajectorySets in "
                    + classes + " partition(s); predicting the outcome needs sets of at least two partitions");
        }
        List<String> inputs = new ArrayList<>();
        List<String> types = new ArrayList<>();
        chooseInputs(where, channels, labelled, inputs, types, skipped);

        int n = labelled.size();
        double[][] x = new double[n][];
        for (int e = 0; e < n; e++) {
            x[e] = rawFeatures(labelled.get(e), inputs, types, settings.resolution());
        }
        boolean[] test = split(labelled, labels);
        int trainSize = 0;
        for (boolean t : test) {
            trainSize += t ? 0 : 1;
        }
        int d = x[0].length;
        double[] mean = new double[d];
        double[] scale = new double[d];
        for (int e = 0; e < n; e++) {
            if (!test[e]) {
                for (int i = 0; i < d; i++) {
                    mean[i] += x[e][i];
                }
            }
        }
        for (int i = 0; i < d; i++) {
            mean[i] /= trainSize;
        }
        for (int e = 0; e < n; e++) {
            if (!test[e]) {
                for (int i = 0; i < d; i++) {
                    double dev = x[e][i] - mean[i];
                    scale[i] += dev * dev;
                }
            }
        }
        for (int i = 0; i < d; i++) {
            double sd = Math.sqrt(scale[i] / trainSize);
            // a constant feature (or one too small to divide by) carries nothing: leave it unscaled
            scale[i] = sd > 1e-12 * Math.max(1.0, Math.abs(mean[i])) ? sd : 1.0;
        }
        double[][] trainX = new double[trainSize][];
        int[] trainY = new int[trainSize];
        List<double[]> testX = new ArrayList<>();
        List<Integer> testY = new ArrayList<>();
        List<String> testIDs = new ArrayList<>();
        for (int e = 0, t = 0; e < n; e++) {
            double[] z = standardise(x[e], mean, scale);
            if (test[e]) {
                testX.add(z);
                testY.add(labels.get(e));
                testIDs.add(labelled.get(e).getID());
            } else {
                trainX[t] = z;
                trainY[t++] = labels.get(e);
            }
        }
        MultilayerPerceptron net = new MultilayerPerceptron(d, settings.hiddenUnits(), partitions, settings.seed());
        MultilayerPerceptron.TrainingResult result = net.train(trainX, trainY, settings.training());
        int trainCorrect = 0;
        for (int e = 0; e < trainSize; e++) {
            trainCorrect += net.classify(trainX[e]) == trainY[e] ? 1 : 0;
        }
        int testCorrect = 0;
        int[] testCounts = new int[partitions];
        for (int e = 0; e < testX.size(); e++) {
            testCorrect += net.classify(testX.get(e)) == testY.get(e) ? 1 : 0;
            testCounts[testY.get(e)]++;
        }
        int majority = Arrays.stream(testCounts).max().orElse(0);
        List<String> sortedTestIDs = new ArrayList<>(new TreeSet<>(testIDs));
        Model m = new Model(inputs, types, mean, scale, net, trainSize, trainCorrect, sortedTestIDs, testCorrect,
                majority, result.epochs(), result.loss());
        provenance = Provenance.of(space, partitioner, channels);
        model = m;
        notes = skipped;
    }

    private void chooseInputs(String where, ChannelExtractor channels, List<TrajectorySet> labelled,
            List<String> inputs, List<String> types, List<String> skipped) {
        boolean explicit = !settings.cueChannels().isEmpty();
        TreeSet<String> candidates = new TreeSet<>();
        if (explicit) {
            candidates.addAll(settings.cueChannels());
        } else if (channels != null && channels.getType() == ChannelExtractor.Type.CUE) {
            for (int p = 0; p < channels.getNumberOfPartitions(); p++) {
                candidates.addAll(channels.getRelevantChannels(p));
            }
            if (candidates.isEmpty()) {
                skipped.add("the CUE ChannelExtractor found no channel: every numeric channel is used");
            }
        }
        boolean everyNumeric = candidates.isEmpty();
        if (everyNumeric) {
            labelled.forEach(s -> candidates.addAll(s.getTrajectoryIDs()));
        }
        for (String id : candidates) {
            Class<?> type = null;
            String typeSet = null;
            List<String> missing = new ArrayList<>();
            List<String> empty = new ArrayList<>();
            for (TrajectorySet s : labelled) {
                GenericTrajectory<?> t = s.getTrajectory(id);
                if (t == null) {
                    missing.add(s.getID());
                    continue;
                }
                if (type == null) {
                    type = t.getType();
                    typeSet = s.getID();
                } else if (type != t.getType()) {
                    throw new EventCharacterisationException(where + ", channel '" + id + "': " + type.getName()
                            + " in TrajectorySet '" + typeSet + "' but " + t.getType().getName()
                            + " in TrajectorySet '" + s.getID() + "'");
                }
                if (t.getPreApplicationTrajectory().isEmpty()) {
                    empty.add(s.getID());
                }
            }
            if (type == null) {
                skipped.add("cue channel '" + id + "' is in no labelled TrajectorySet: not used");
                continue;
            }
            if (!RelativeTimeResampler.isNumeric(type)) {
                if (explicit) {
                    throw new EventCharacterisationException(where + ": parameter CueChannels names '" + id
                            + "', which holds the categorical type " + type.getName()
                            + "; the network takes numeric channels only");
                }
                if (!everyNumeric) {
                    skipped.add("cue channel '" + id + "' holds the categorical type " + type.getName() + ": not used");
                }
                continue;
            }
            if (!missing.isEmpty()) {
                skipped.add("cue channel '" + id + "' missing in TrajectorySets " + IdLists.abbreviate(missing) + ": not used");
                continue;
            }
            if (!empty.isEmpty()) {
                skipped.add("cue channel '" + id + "' has no pre-application sample in TrajectorySets "
                        + IdLists.abbreviate(empty) + ": not used");
                continue;
            }
            inputs.add(id);
            types.add(type.getCanonicalName());
        }
        if (inputs.isEmpty()) {
            throw new EventCharacterisationException(where + ": no usable cue channel among " + candidates
                    + (skipped.isEmpty() ? "" : " (" + String.join("; ", skipped) + ")"));
        }
    }

    /** The held-out flags of the stratified split (class comment), in the order of {@code labelled}. */
    private boolean[] split(List<TrajectorySet> labelled, List<Integer> labels) {
        boolean[] test = new boolean[labelled.size()];
        TreeMap<Integer, Integer> seen = new TreeMap<>();
        double f = settings.testFraction();
        for (int e = 0; e < labelled.size(); e++) { // labelled is in ID order (the space's order)
            int i = seen.merge(labels.get(e), 1, Integer::sum) - 1;
            test[e] = Math.floor((i + 1) * f) > Math.floor(i * f);
        }
        return test;
    }

    private static double[] rawFeatures(TrajectorySet s, List<String> inputs, List<String> types, int resolution) {
        List<double[]> parts = new ArrayList<>();
        int d = 0;
        for (int c = 0; c < inputs.size(); c++) {
            String id = inputs.get(c);
            GenericTrajectory<?> t = s.getTrajectory(id);
            if (t == null) {
                throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "' has no cue channel '" + id + "'");
            }
            if (!t.getType().getCanonicalName().equals(types.get(c))) {
                throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "', cue channel '" + id
                        + "': " + t.getType().getCanonicalName() + " where the network was trained on " + types.get(c));
            }
            GenericTrajectory<?> pre = t.getPreApplicationTrajectory();
            if (pre.isEmpty()) {
                throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "', cue channel '" + id
                        + "': no pre-application sample");
            }
            double[][] r;
            try {
                r = RelativeTimeResampler.resampleNumeric(pre, resolution);
            } catch (EventCharacterisationException e) {
                throw new EventCharacterisationException("TrajectorySet '" + s.getID() + "': " + e.getMessage());
            }
            for (double[] component : r) {
                parts.add(component);
                d += component.length;
            }
        }
        double[] x = new double[d];
        int at = 0;
        for (double[] p : parts) {
            System.arraycopy(p, 0, x, at, p.length);
            at += p.length;
        }
        return x;
    }

    private static double[] standardise(double[] x, double[] mean, double[] scale) {
        double[] z = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            z[i] = (x[i] - mean[i]) / scale[i];
        }
        return z;
    }

    private Model requireModel() {
        if (model == null) {
            throw new IllegalStateException("NeuralNetworkEventCharacteriser: nothing characterised yet");
        }
        return model;
    }

    /**
     * The outcome partition the network expects of {@code set} from its cue phase, with the
     * probability of every partition.
     *
     * @throws IllegalStateException          before anything was characterised
     * @throws EventCharacterisationException if the set lacks a cue channel, holds it in another
     *                                        type, has no pre-application sample in it, or a value is
     *                                        not finite
     */
    public Prediction predict(TrajectorySet set) {
        Model m = requireModel();
        double[] z = standardise(rawFeatures(set, m.inputChannels(), m.inputTypes(), settings.resolution()),
                m.featureMean, m.featureScale);
        double[] p = m.network.probabilities(z);
        return new Prediction(MultilayerPerceptron.argmax(p), p);
    }

    /** What training learned (for writers and inspection). */
    public Model getModel() {
        return requireModel();
    }

    /** The cue channels the network reads, in ID order. */
    public List<String> getInputChannels() {
        return requireModel().inputChannels();
    }

    /** The fraction of held-out sets put in their partition; empty where none was held out. */
    public OptionalDouble getTestAccuracy() {
        Model m = requireModel();
        return m.testSetIDs().isEmpty() ? OptionalDouble.empty()
                : OptionalDouble.of((double) m.testCorrect() / m.testSetIDs().size());
    }

    /**
     * The accuracy of always answering the largest partition among the held-out sets: the chance
     * level {@link #getTestAccuracy()} is to be read against; empty where none was held out.
     */
    public OptionalDouble getMajorityRate() {
        Model m = requireModel();
        return m.testSetIDs().isEmpty() ? OptionalDouble.empty()
                : OptionalDouble.of((double) m.testMajority() / m.testSetIDs().size());
    }

    /** The fraction of training sets put in their partition. */
    public double getTrainingAccuracy() {
        Model m = requireModel();
        return (double) m.trainingCorrect() / m.trainingSize();
    }

    /** The number of held-out sets. */
    public int getTestSize() {
        return requireModel().testSetIDs().size();
    }

    @Override
    public boolean isCharacterised() {
        return model != null;
    }

    @Override
    public Provenance getProvenance() {
        if (provenance == null) {
            throw new IllegalStateException("NeuralNetworkEventCharacteriser: nothing characterised yet");
        }
        return provenance;
    }

    @Override
    public Set<String> getCharacterisedChannels() {
        return model == null ? Set.of() : Collections.unmodifiableSet(new TreeSet<>(model.inputChannels()));
    }

    @Override
    public List<String> getNotes() {
        return Collections.unmodifiableList(notes);
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof NeuralNetworkEventCharacteriser c && settings.equals(c.settings)
                && Objects.equals(provenance, c.provenance) && Objects.equals(model, c.model) && notes.equals(c.notes);
    }

    @Override
    public int hashCode() {
        return settings.hashCode() * 31 + Objects.hashCode(model);
    }

    @Override
    public String toString() {
        return "NeuralNetworkEventCharacteriser[" + (model == null ? "untrained" : model.toString()) + "]";
    }

    private record ModelSerialForm(List<String> inputChannels, List<String> inputTypes, ChunkedArray featureMean,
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
                return new Model(inputChannels, inputTypes, featureMean.get(double[].class, MultilayerPerceptron.MAX_PARAMETERS),
                        featureScale.get(double[].class, MultilayerPerceptron.MAX_PARAMETERS), network, trainingSize,
                        trainingCorrect, tests, testCorrect, testMajority, epochs, trainingLoss);
            } catch (RuntimeException e) {
                throw new InvalidObjectException("corrupt NeuralNetworkEventCharacteriser.Model: " + e.getMessage());
            }
        }
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        try {
            Objects.requireNonNull(settings, "settings");
            Objects.requireNonNull(notes, "notes");
            if ((model == null) != (provenance == null)) {
                throw new IllegalArgumentException("model and provenance must both be present or both absent");
            }
            if (model != null) {
                checkModel(settings, model, provenance.numberOfPartitions());
            }
            notes = new ArrayList<>(notes);
        } catch (RuntimeException e) {
            throw new InvalidObjectException("corrupt NeuralNetworkEventCharacteriser: " + e.getMessage());
        }
    }
}
