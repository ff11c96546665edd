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

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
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
 * <p>Config parameters: see {@link NeuralNetworkSettings}. Not thread-safe while {@link #characterise}
 * runs; a trained instance may be queried ({@link #predict}) from many threads.
 */
public final class NeuralNetworkEventCharacteriser implements EventCharacteriser {
    @Serial
    private static final long serialVersionUID = 1L;

    private final NeuralNetworkSettings settings;
    private Provenance provenance;
    private NeuralNetworkModel model;
    private ArrayList<String> notes = new ArrayList<>();

    /** A characteriser with the default settings. */
    public NeuralNetworkEventCharacteriser() {
        this(NeuralNetworkSettings.DEFAULT);
    }

    public NeuralNetworkEventCharacteriser(NeuralNetworkSettings settings) {
        this.settings = Objects.requireNonNull(settings, "settings");
    }

    /** A characterisation made before (for readers). */
    public static NeuralNetworkEventCharacteriser of(NeuralNetworkSettings settings, Provenance provenance, NeuralNetworkModel model,
            List<String> notes) {
        NeuralNetworkEventCharacteriser c = new NeuralNetworkEventCharacteriser(settings);
        c.provenance = Objects.requireNonNull(provenance, "provenance");
        c.model = Objects.requireNonNull(model, "model");
        checkModel(settings, model, provenance.numberOfPartitions());
        c.notes = new ArrayList<>(notes);
        return c;
    }

    private static void checkModel(NeuralNetworkSettings settings, NeuralNetworkModel model, int partitions) {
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
        if (features != model.sharedNetwork().getInputs()) {
            throw new IllegalArgumentException("model: its channels give " + features + " features at resolution "
                    + settings.resolution() + " but the network has " + model.sharedNetwork().getInputs() + " inputs");
        }
        if (model.sharedNetwork().getOutputs() != partitions) {
            throw new IllegalArgumentException("model: " + model.sharedNetwork().getOutputs() + " outputs for "
                    + partitions + " partitions");
        }
    }

    public NeuralNetworkSettings getSettings() {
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
        ArrayList<String> skipped = new ArrayList<>();
        Labelled labelled = label(where, space, partitioner, skipped);
        List<String> inputs = new ArrayList<>();
        List<String> types = new ArrayList<>();
        chooseInputs(where, channels, labelled.sets(), inputs, types, skipped);
        boolean[] test = split(labelled.sets(), labelled.labels());
        Examples examples = standardise(labelled, inputs, types, test);
        MultilayerPerceptron net = new MultilayerPerceptron(examples.features(), settings.hiddenUnits(),
                labelled.partitions(), settings.seed());
        MultilayerPerceptron.TrainingResult result = net.train(examples.trainX(), examples.trainY(), settings.training());
        model = evaluate(net, result, examples, inputs, types, labelled.partitions());
        provenance = Provenance.of(space, partitioner, channels);
        notes = skipped;
    }

    /** The TrajectorySets of a partition, in the space's ID order, with their partitions. */
    private record Labelled(List<TrajectorySet> sets, List<Integer> labels, int partitions) {
    }

    /** The sets the partitioner puts in a partition (the others are noted in {@code skipped}). */
    private static Labelled label(String where, ApplicationSpace space, Partitioner partitioner, List<String> skipped) {
        int partitions = partitioner.getNumberOfPartitions();
        if (partitions < 2) {
            throw new EventCharacterisationException(where + ": the Partitioner has " + partitions
                    + " partition(s); predicting the outcome needs at least two");
        }
        List<TrajectorySet> sets = new ArrayList<>();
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
                sets.add(s);
                labels.add(p);
            }
        }
        if (unknown > 0) {
            skipped.add(unknown + " TrajectorySet(s) in no partition: not used");
        }
        long classes = labels.stream().distinct().count();
        if (classes < 2) {
            throw new EventCharacterisationException(where + ": " + sets.size() + " TrajectorySets in "
                    + classes + " partition(s); predicting the outcome needs sets of at least two partitions");
        }
        return new Labelled(sets, labels, partitions);
    }

    /**
     * The standardised examples: training rows and labels, the held-out rows and labels and IDs,
     * and the training mean and scale of every feature.
     */
    private record Examples(int features, double[] mean, double[] scale, double[][] trainX, int[] trainY,
            List<double[]> testX, List<Integer> testY, List<String> testIDs) {
    }

    /**
     * The features of every labelled set, standardised by the mean and standard deviation over the
     * training sets (a constant feature is left unscaled), split by {@code test}.
     */
    private Examples standardise(Labelled labelled, List<String> inputs, List<String> types, boolean[] test) {
        List<TrajectorySet> sets = labelled.sets();
        int n = sets.size();
        double[][] x = new double[n][];
        for (int e = 0; e < n; e++) {
            x[e] = rawFeatures(sets.get(e), inputs, types, settings.resolution());
        }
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
                testY.add(labelled.labels().get(e));
                testIDs.add(sets.get(e).getID());
            } else {
                trainX[t] = z;
                trainY[t++] = labelled.labels().get(e);
            }
        }
        return new Examples(d, mean, scale, trainX, trainY, testX, testY, testIDs);
    }

    /** The model of the trained {@code net}, with its accuracy on the training and held-out sets. */
    private static NeuralNetworkModel evaluate(MultilayerPerceptron net, MultilayerPerceptron.TrainingResult result,
            Examples ex, List<String> inputs, List<String> types, int partitions) {
        int trainCorrect = 0;
        for (int e = 0; e < ex.trainX().length; e++) {
            trainCorrect += net.classify(ex.trainX()[e]) == ex.trainY()[e] ? 1 : 0;
        }
        int testCorrect = 0;
        int[] testCounts = new int[partitions];
        for (int e = 0; e < ex.testX().size(); e++) {
            testCorrect += net.classify(ex.testX().get(e)) == ex.testY().get(e) ? 1 : 0;
            testCounts[ex.testY().get(e)]++;
        }
        int majority = Arrays.stream(testCounts).max().orElse(0);
        List<String> sortedTestIDs = new ArrayList<>(new TreeSet<>(ex.testIDs()));
        return new NeuralNetworkModel(inputs, types, ex.mean(), ex.scale(), net, ex.trainX().length, trainCorrect,
                sortedTestIDs, testCorrect, majority, result.epochs(), result.loss());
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

    private NeuralNetworkModel requireModel() {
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
        NeuralNetworkModel m = requireModel();
        double[] z = standardise(rawFeatures(set, m.inputChannels(), m.inputTypes(), settings.resolution()),
                m.sharedMean(), m.sharedScale());
        double[] p = m.sharedNetwork().probabilities(z);
        return new Prediction(MultilayerPerceptron.argmax(p), p);
    }

    /** What training learned (for writers and inspection). */
    public NeuralNetworkModel getModel() {
        return requireModel();
    }

    /** The cue channels the network reads, in ID order. */
    public List<String> getInputChannels() {
        return requireModel().inputChannels();
    }

    /** The fraction of held-out sets put in their partition; empty where none was held out. */
    public OptionalDouble getTestAccuracy() {
        NeuralNetworkModel m = requireModel();
        return m.testSetIDs().isEmpty() ? OptionalDouble.empty()
                : OptionalDouble.of((double) m.testCorrect() / m.testSetIDs().size());
    }

    /**
     * The accuracy of always answering the largest partition among the held-out sets: the chance
     * level {@link #getTestAccuracy()} is to be read against; empty where none was held out.
     */
    public OptionalDouble getMajorityRate() {
        NeuralNetworkModel m = requireModel();
        return m.testSetIDs().isEmpty() ? OptionalDouble.empty()
                : OptionalDouble.of((double) m.testMajority() / m.testSetIDs().size());
    }

    /** The fraction of training sets put in their partition. */
    public double getTrainingAccuracy() {
        NeuralNetworkModel m = requireModel();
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
