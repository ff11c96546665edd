package macs.ofai.learning.modules.evaluation;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Stream;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.CueSpace;
import macs.ofai.learning.characterisation.EventCharacterisationException;
import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.EventCharacterisationModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.RelevantSensorChannelExtractionModule;
import macs.ofai.learning.modules.learningcontrol.DataSupplyControl;
import macs.ofai.learning.modules.management.Deployment;
import macs.ofai.learning.modules.management.DeploymentReader;
import macs.ofai.learning.modules.management.ModuleConfig;
import macs.ofai.learning.modules.management.ModuleConfigException;
import macs.ofai.learning.modules.repository.AffordanceDatabase;
import macs.ofai.learning.modules.repository.AffordanceWords;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.CueMatch;
import macs.ofai.learning.modules.repository.CuePrediction;
import macs.ofai.learning.modules.repository.DatabaseLocation;
import macs.ofai.learning.modules.repository.LearnedPartition;
import macs.ofai.learning.modules.repository.RepositoryException;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.SerialFilter;

/**
 * {@code bin/affordances evaluate}: how well the learned affordances foresee (DESIGN 13). Learns a
 * behaviour's affordances from one recording as a deployment's learning modules would (or takes
 * them from a stored repository), foresees the outcome of every application of another recording
 * from its pre-application view ({@link CuePrediction}), and scores the answers against the truth
 * beside two baselines on the same data: always the majority class of the training, and
 * 1-nearest-neighbour on the training sets' pre-application views (standardised, as
 * {@link CueSpace} compares them) of the cue channels the learning chose and, second, of every
 * candidate cue channel. With them the quality of the partitions: per class of the training's
 * truth, the Jaccard index of the DSG that holds its sets best (a DSG of a single set counts as
 * learning nothing: Jaccard 0).
 *
 * <p>An outcome DSG is named by the majority class of its training members; the class foreseen is
 * the one of the largest probability summed over its DSGs; an unknown situation is the answer
 * {@value ClassScores#UNKNOWN}, wrong for every class.
 *
 * <pre>
 * AffordanceEvaluation (--train REC | --store REPOSITORY --train REC) --test REC
 *     [--behaviour drive-forward] [--deployment FILE] [--train-labels FILE] [--test-labels FILE] [--json]
 * </pre>
 * A recording REC is a folder holding an ApplicationSpacesModule (its one sub-folder that holds the
 * behaviour's space, or REC itself) and its truth: {@code applications.tsv} (the simulator's
 * application log) or {@code labels.tsv} ({@link GroundTruth}); {@code --train-labels} and
 * {@code --test-labels} name the truth elsewhere (a {@code .tsv} with a behaviour in its first
 * field is read as an application log, else as labels). Exit status: 0 evaluated, 1 a recording
 * or the repository cannot be read or learned from, 2 wrong usage.
 */
public final class AffordanceEvaluation {
    public static final int OK = 0;
    public static final int FAILED = 1;
    public static final int USAGE = 2;

    /** The deployment whose learning modules learn, relative to the project folder. */
    public static final String DEFAULT_DEPLOYMENT = "config/deployments/kurt2-sim.xml";

    private static final CommandLine.Option TRAIN = CommandLine.Option.value("--train", "<recording>",
            "learn from this recording (with --store: the learned sets, for the partitions' Jaccard and the baselines)")
            .asRequired();
    private static final CommandLine.Option STORE = CommandLine.Option.value("--store", "<repository>",
            "take the affordances from this repository (its folder or .sqlite file) instead of learning them");
    private static final CommandLine.Option TEST = CommandLine.Option.value("--test", "<recording>",
            "foresee the applications of this recording").asRequired();
    private static final CommandLine.Option BEHAVIOUR = CommandLine.Option.value("--behaviour", "<b>",
            "the behaviour (default drive-forward)");
    private static final CommandLine.Option DEPLOYMENT = CommandLine.Option.value("--deployment", "<file>",
            "whose PartitioningModule, RelevantSensorChannelExtractionModules and EventCharacterisationModules"
                    + " learn (default " + DEFAULT_DEPLOYMENT + ")");
    private static final CommandLine.Option TRAIN_LABELS = CommandLine.Option.value("--train-labels", "<file>",
            "the truth of the training sets (default: the recording's applications.tsv or labels.tsv)");
    private static final CommandLine.Option TEST_LABELS = CommandLine.Option.value("--test-labels", "<file>",
            "the same for the test sets");
    private static final CommandLine.Option JSON = CommandLine.Option.flag("--json", "one JSON object instead of the tables");

    /** The command, declared once: its parsing and its usage come from here. */
    static final CommandLine COMMAND = new CommandLine("evaluate", List.of(STORE, TRAIN, TEST, BEHAVIOUR, DEPLOYMENT,
            TRAIN_LABELS, TEST_LABELS, JSON), List.of());

    static final String HELP = "AffordanceEvaluation: how well the affordances foresee what a behaviour will do\n\n"
            + COMMAND.usage("usage: bin/affordances ", "                       ") + "\n\n"
            + CommandLine.help(List.of(COMMAND)) + "\n\n"
            + """
            a recording: a folder with an ApplicationSpacesModule and applications.tsv (Kurt2Record
            writes both) or labels.tsv (<TrajectorySet ID><TAB><class> a line)
            exit status: 0 evaluated, 1 cannot read or learn, 2 wrong usage
            """;

    private AffordanceEvaluation() {
    }

    /** Wrong usage. */
    static final class UsageException extends Exception {
        private static final long serialVersionUID = 1L;

        UsageException(String m) {
            super(m);
        }
    }

    /** A recording or repository that cannot be read or learned from. */
    public static final class EvaluationException extends Exception {
        private static final long serialVersionUID = 1L;

        EvaluationException(String m, Throwable cause) {
            super(m, cause);
        }

        EvaluationException(String m) {
            super(m);
        }
    }

    /** What to evaluate. */
    public record Options(Path train, Path store, Path test, String behaviour, Path deployment, Path trainLabels,
            Path testLabels, boolean json) {
    }

    /** A class of the training truth and the DSG that holds its sets best. */
    public record PartitionQuality(String truthClass, int sets, int dsg, int dsgSets, double jaccard) {
    }

    /** The scores of one way of answering. */
    public record Answerer(String name, List<String> channels, ClassScores scores) {
    }

    /**
     * The evaluation.
     *
     * @param partitions  per training class (and union of classes), the best DSG
     * @param answerers   the affordances first, then the majority and the 1-NN baselines
     * @param unknown     the test sets the affordances called unknown situations
     * @param methods     who answered, by number of test sets
     */
    public record Result(String behaviour, String trainedOn, int trainSets, int dsgs, String testedOn, int testSets,
            List<PartitionQuality> partitions, List<Answerer> answerers, int unknown, Map<String, Integer> methods,
            List<String> dsgDescriptions, List<String> wrong, List<String> notes) {

        /** The scores of the answerer of that name. */
        public ClassScores scores(String name) {
            return answerers.stream().filter(a -> a.name().equals(name)).findFirst().orElseThrow().scores();
        }
    }

    public static void main(String[] args) {
        SerialFilter.install();
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command; @return the exit status */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        Options o;
        try {
            o = parse(args);
        } catch (UsageException e) {
            err.println("AffordanceEvaluation: " + e.getMessage());
            err.print(HELP);
            return USAGE;
        }
        if (o == null) {
            out.print(HELP);
            return OK;
        }
        try {
            Result r = evaluate(o);
            out.print(o.json() ? json(r) : text(r));
            return OK;
        } catch (EvaluationException e) {
            err.println("AffordanceEvaluation: " + e.getMessage());
            return FAILED;
        }
    }

    static Options parse(String[] args) throws UsageException {
        CommandLine.Parsed p;
        try {
            p = COMMAND.parse(List.of(args));
        } catch (CommandLine.UsageException e) {
            throw new UsageException(e.getMessage());
        }
        if (p.help()) {
            return null;
        }
        return new Options(path(p, TRAIN), path(p, STORE), path(p, TEST), p.value(BEHAVIOUR.name()).orElse("drive-forward"),
                path(p, DEPLOYMENT), path(p, TRAIN_LABELS), path(p, TEST_LABELS), p.has(JSON.name()));
    }

    private static Path path(CommandLine.Parsed p, CommandLine.Option o) {
        return p.value(o.name()).map(Path::of).orElse(null);
    }

    /** A recording's sets of the behaviour and their truth. */
    record Recording(Path folder, Path module, ApplicationSpace space, GroundTruth truth) {
    }

    /**
     * Evaluates as {@code o} says.
     *
     * @throws EvaluationException naming the recording, file or module that cannot be read or learned from
     */
    public static Result evaluate(Options o) throws EvaluationException {
        List<String> notes = new ArrayList<>();
        Path deploymentFile = o.deployment() != null ? o.deployment() : projectFolder().resolve(DEFAULT_DEPLOYMENT);
        Learning learning = Learning.of(deploymentFile);
        Recording train = recording(o.train(), o.behaviour(), o.trainLabels(), "--train");
        Recording test = recording(o.test(), o.behaviour(), o.testLabels(), "--test");
        BehaviourAffordances entry;
        String trainedOn;
        if (o.store() != null) {
            entry = stored(o.store(), o.behaviour());
            trainedOn = o.store() + " (the sets of " + o.train() + ")";
        } else {
            entry = learning.learn(train.module(), o.behaviour(), notes);
            trainedOn = o.train().toString();
        }
        return evaluate(entry, train, test, learning.ignoredCueChannels(), trainedOn, notes);
    }

    /** Evaluates {@code entry} on {@code test}, with baselines learned on {@code train}. */
    static Result evaluate(BehaviourAffordances entry, Recording train, Recording test, SortedSet<String> ignored,
            String trainedOn, List<String> notes) throws EvaluationException {
        List<TrajectorySet> trainSets = labelled(train, notes, "training");
        if (!entry.trajectorySetIDs().isEmpty()) {
            // what the learning learned from: the partitions' quality and the baselines on the same sets
            int before = trainSets.size();
            trainSets = trainSets.stream().filter(s -> entry.trajectorySetIDs().contains(s.getID())).toList();
            if (trainSets.size() < before) {
                notes.add("training: " + (before - trainSets.size()) + " labelled TrajectorySet(s) of " + train.folder()
                        + " were not learned from (the learning saw " + entry.trajectorySetIDs().size() + "): left out");
            }
            if (trainSets.isEmpty()) {
                throw new EvaluationException("the learning of '" + entry.behaviour() + "' was made from none of the "
                        + "labelled TrajectorySets of " + train.folder());
            }
        }
        List<TrajectorySet> testSets = labelled(test, notes, "test");
        List<String> trainTruth = trainSets.stream().map(s -> train.truth().classOf(s)).toList();
        List<String> testTruth = testSets.stream().map(s -> test.truth().classOf(s)).toList();
        // the class of each DSG: the majority of its labelled training members
        Map<Integer, String> dsgClass = new TreeMap<>();
        for (LearnedPartition p : entry.partitions()) {
            Map<String, Integer> counts = new TreeMap<>();
            for (String id : p.members()) {
                String c = train.truth().classOf(id);
                if (c != null) {
                    counts.merge(c, 1, Integer::sum);
                }
            }
            dsgClass.put(p.number(), counts.isEmpty() ? "DSG " + p.number()
                    : counts.entrySet().stream().max(Map.Entry.<String, Integer>comparingByValue()
                            .thenComparing(Map.Entry.comparingByKey(Comparator.reverseOrder()))).orElseThrow().getKey());
        }
        List<PartitionQuality> quality = partitionQuality(entry.partitions(),
                trainSets.stream().map(TrajectorySet::getID).toList(), trainTruth);
        List<String> predicted = new ArrayList<>();
        TreeSet<String> cueChannels = new TreeSet<>();
        entry.events().stream().filter(e -> e.kind() == macs.ofai.learning.modules.repository.AffordanceEvent.Kind.CUE)
                .forEach(e -> cueChannels.addAll(e.channels()));
        int unknown = 0;
        Map<String, Integer> methods = new TreeMap<>();
        List<String> wrong = new ArrayList<>();
        for (TrajectorySet s : testSets) {
            try {
                CuePrediction p = CuePrediction.of(entry, s, "test TrajectorySet '" + s.getID() + "'");
                methods.merge(p.method(), 1, Integer::sum);
                if (p.unknown()) {
                    unknown++;
                    predicted.add(ClassScores.UNKNOWN);
                } else {
                    predicted.add(mostProbableClass(p, dsgClass));
                }
                String truth = test.truth().classOf(s);
                if (!truth.equals(predicted.get(predicted.size() - 1))) {
                    wrong.add(String.format(Locale.ROOT, "%s: %s, foreseen %s (cue event %s at %.3f; %s)", s.getID(), truth,
                            predicted.get(predicted.size() - 1), p.cueEvent(), p.cueDistance(), p.outcomes().stream()
                                    .map(o -> "DSG " + o.partition() + " " + String.format(Locale.ROOT, "%.2f", o.probability()))
                                    .toList()));
                }
            } catch (CueMatch.CueException e) {
                notes.add(e.getMessage() + ": no prediction (unknown)");
                predicted.add(ClassScores.UNKNOWN);
            }
        }
        List<Answerer> answerers = new ArrayList<>();
        answerers.add(new Answerer("affordances", List.copyOf(cueChannels), ClassScores.of(testTruth, predicted)));
        String majority = majority(trainTruth);
        answerers.add(new Answerer("majority", List.of(), ClassScores.of(testTruth,
                testTruth.stream().map(t -> majority).toList())));
        if (!cueChannels.isEmpty()) {
            answerers.add(nearestNeighbour("1-NN cue channels", cueChannels, trainSets, trainTruth, testSets, testTruth,
                    notes));
        }
        TreeSet<String> candidates = new TreeSet<>();
        trainSets.forEach(s -> candidates.addAll(s.getTrajectoryIDs()));
        candidates.removeAll(ignored);
        answerers.add(nearestNeighbour("1-NN all candidate channels", candidates, trainSets, trainTruth, testSets,
                testTruth, notes));
        List<String> described = new ArrayList<>();
        for (LearnedPartition p : entry.partitions()) {
            Map<String, Integer> counts = new TreeMap<>();
            p.members().forEach(id -> counts.merge(String.valueOf(train.truth().classOf(id)), 1, Integer::sum));
            List<String> others = p.members().stream()
                    .filter(id -> !dsgClass.get(p.number()).equals(train.truth().classOf(id))).limit(6).toList();
            described.add("DSG " + p.number() + " (" + dsgClass.get(p.number()) + "): " + p.members().size() + " sets "
                    + counts + (others.isEmpty() ? "" : ", others e.g. " + others) + "; "
                    + String.join(", ", p.dsg().stream().map(Object::toString).toList()));
            var o = entry.event(macs.ofai.learning.modules.repository.AffordanceEvent.idOf(entry.behaviour(),
                    entry.partitioner(), p.number(), macs.ofai.learning.modules.repository.AffordanceEvent.Kind.OUTCOME));
            if (o != null) {
                described.add("  outcome: " + AffordanceWords.describe(entry, o));
            }
        }
        for (var c : entry.characterisers().entrySet()) {
            if (c.getValue() instanceof macs.ofai.learning.characterisation.PrototypeEventCharacteriser pc
                    && pc.getCueModel().isPresent()) {
                var m = pc.getCueModel().get();
                described.add(String.format(Locale.ROOT, "cue model of %s: %d cue events on %s from %d sets; mode threshold %s,"
                        + " bandwidth %.3f, unknown beyond %.3f; cross-validated accuracy %.3f, macro-F1 %.3f", c.getKey(),
                        m.getEvents().size(), m.getSpace().channelIDs(), m.getNumberOfSets(), m.getModeThreshold(),
                        m.getBandwidth(), m.getUnknownDistance(), m.getValidationAccuracy(), m.getValidationMacroF1()));
            }
        }
        for (var e : entry.events()) {
            if (e.kind() == macs.ofai.learning.modules.repository.AffordanceEvent.Kind.CUE) {
                described.add("cue event " + e.partition() + " (" + e.support() + " sets): " + AffordanceWords.describe(entry, e));
            }
        }
        return new Result(entry.behaviour(), trainedOn, trainSets.size(), entry.partitions().size(),
                test.folder().toString(), testSets.size(), quality, answerers, unknown, methods, described, wrong, notes);
    }

    /**
     * The class of the largest probability: the sum over the outcome DSGs named by it (several DSGs
     * may be of one class, e.g. blocked head-on and blocked at a corner); the first in order on a tie.
     */
    static String mostProbableClass(CuePrediction p, Map<Integer, String> dsgClass) {
        Map<String, Double> byClass = new TreeMap<>();
        for (CuePrediction.Outcome o : p.outcomes()) {
            byClass.merge(dsgClass.getOrDefault(o.partition(), "DSG " + o.partition()), o.probability(), Double::sum);
        }
        String best = null;
        for (Map.Entry<String, Double> e : byClass.entrySet()) {
            if (best == null || e.getValue() > byClass.get(best)) {
                best = e.getKey();
            }
        }
        return best;
    }

    /** The most frequent class (the first in order on a tie). */
    static String majority(List<String> truth) {
        Map<String, Integer> counts = new TreeMap<>();
        truth.forEach(t -> counts.merge(t, 1, Integer::sum));
        String best = null;
        for (Map.Entry<String, Integer> e : counts.entrySet()) {
            if (best == null || e.getValue() > counts.get(best)) {
                best = e.getKey();
            }
        }
        return best;
    }

    /**
     * Per class of {@code truth} (and, where the classes hold BLOCKED beside others, TRAVERSABLE =
     * every class but BLOCKED), the DSG of the best Jaccard index over the labelled sets; DSGs of one
     * set count as nothing.
     */
    static List<PartitionQuality> partitionQuality(List<LearnedPartition> partitions, List<String> sets, List<String> truth) {
        Map<String, TreeSet<String>> classes = new TreeMap<>();
        for (int i = 0; i < sets.size(); i++) {
            classes.computeIfAbsent(truth.get(i), k -> new TreeSet<>()).add(sets.get(i));
        }
        if (classes.containsKey("BLOCKED") && classes.size() > 2) {
            TreeSet<String> traversable = new TreeSet<>();
            classes.forEach((c, ids) -> {
                if (!c.equals("BLOCKED")) {
                    traversable.addAll(ids);
                }
            });
            classes.put("TRAVERSABLE", traversable);
        }
        TreeSet<String> labelled = new TreeSet<>(sets);
        List<PartitionQuality> out = new ArrayList<>();
        for (Map.Entry<String, TreeSet<String>> c : classes.entrySet()) {
            int bestDsg = -1;
            int bestSize = 0;
            double best = 0;
            for (LearnedPartition p : partitions) {
                TreeSet<String> members = new TreeSet<>(p.members());
                members.retainAll(labelled);
                if (members.size() < 2) {
                    continue;
                }
                int both = 0;
                for (String id : members) {
                    both += c.getValue().contains(id) ? 1 : 0;
                }
                double j = (double) both / (members.size() + c.getValue().size() - both);
                if (j > best) {
                    best = j;
                    bestDsg = p.number();
                    bestSize = members.size();
                }
            }
            out.add(new PartitionQuality(c.getKey(), c.getValue().size(), bestDsg, bestSize, best));
        }
        return out;
    }

    private static Answerer nearestNeighbour(String name, SortedSet<String> channels, List<TrajectorySet> train,
            List<String> trainTruth, List<TrajectorySet> test, List<String> testTruth, List<String> notes)
            throws EvaluationException {
        List<TrajectorySet> usable = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        TreeSet<String> common = new TreeSet<>(channels);
        for (TrajectorySet s : train) {
            common.retainAll(s.getTrajectoryIDs());
        }
        if (common.isEmpty()) {
            throw new EvaluationException(name + ": no channel of " + channels + " is in every training set");
        }
        try {
            // fitted on the sets it covers only (CueSpace.fit): those are the neighbours
            CueSpace space = CueSpace.fit(train, common, CueSpace.DEFAULT_POINTS);
            for (int i = 0; i < train.size(); i++) {
                if (space.covers(train.get(i))) {
                    usable.add(train.get(i));
                    labels.add(trainTruth.get(i));
                }
            }
            List<CueSpace.View> views = usable.stream().map(space::view).toList();
            List<String> predicted = new ArrayList<>();
            int missing = 0;
            for (TrajectorySet s : test) {
                if (!space.covers(s)) {
                    predicted.add(ClassScores.UNKNOWN);
                    missing++;
                    continue;
                }
                CueSpace.View x = space.view(s);
                double least = Double.POSITIVE_INFINITY;
                String label = null;
                for (int i = 0; i < views.size(); i++) {
                    double d = space.distance(x, views.get(i));
                    if (d < least) {
                        least = d;
                        label = labels.get(i);
                    }
                }
                predicted.add(label);
            }
            if (missing > 0) {
                notes.add(name + ": " + missing + " test set(s) lack a channel of " + common + ": unknown");
            }
            return new Answerer(name, List.copyOf(common), ClassScores.of(testTruth, predicted));
        } catch (EventCharacterisationException e) {
            throw new EvaluationException(name + ": " + e.getMessage(), e);
        }
    }

    /** The sets of the recording's space that its truth names, in ID order; the others said in the notes. */
    private static List<TrajectorySet> labelled(Recording r, List<String> notes, String what) throws EvaluationException {
        List<TrajectorySet> out = new ArrayList<>();
        int without = 0;
        List<TrajectorySet> all = new ArrayList<>(r.space().getTrajectorySets());
        all.sort(Comparator.comparing(TrajectorySet::getID));
        for (TrajectorySet s : all) {
            if (r.truth().classOf(s) == null) {
                without++;
            } else {
                out.add(s);
            }
        }
        if (without > 0) {
            notes.add(what + ": " + without + " TrajectorySet(s) of " + r.folder() + " have no truth in " + r.truth().file()
                    + ": left out");
        }
        if (out.isEmpty()) {
            throw new EvaluationException(what + " recording " + r.folder() + ": none of its " + all.size()
                    + " TrajectorySets of '" + r.space().getID() + "' has a truth in " + r.truth().file());
        }
        return out;
    }

    static Recording recording(Path folder, String behaviour, Path labels, String option) throws EvaluationException {
        if (!Files.isDirectory(folder)) {
            throw new EvaluationException(option + " " + folder + ": " + (Files.exists(folder) ? "is not a folder"
                    : "does not exist"));
        }
        Path module = null;
        if (Files.isDirectory(folder.resolve(behaviour))) {
            module = folder;
        } else {
            try (Stream<Path> s = Files.list(folder)) {
                List<Path> found = s.filter(p -> Files.isDirectory(p.resolve(behaviour))).sorted().toList();
                if (found.size() > 1) {
                    throw new EvaluationException(option + " " + folder + ": " + found.size() + " ApplicationSpacesModules "
                            + "hold a space '" + behaviour + "' (" + found + "); name one");
                }
                module = found.isEmpty() ? null : found.get(0);
            } catch (IOException e) {
                throw new EvaluationException(option + " " + folder + ": " + e.getMessage(), e);
            }
        }
        if (module == null) {
            throw new EvaluationException(option + " " + folder + ": holds no ApplicationSpacesModule with a space '"
                    + behaviour + "' (a folder " + behaviour + "/ in it or in one of its sub-folders)");
        }
        Path truthFile = labels;
        if (truthFile == null) {
            for (Path p : List.of(folder.resolve("applications.tsv"), folder.resolve("labels.tsv"))) {
                if (Files.isRegularFile(p)) {
                    truthFile = p;
                    break;
                }
            }
        }
        if (truthFile == null) {
            throw new EvaluationException(option + " " + folder + ": no applications.tsv or labels.tsv with the truth "
                    + "(name one with " + option + "-labels)");
        }
        GroundTruth truth;
        try {
            truth = isApplicationLog(truthFile) ? GroundTruth.ofApplicationLog(truthFile, behaviour)
                    : GroundTruth.ofLabels(truthFile);
        } catch (IOException e) {
            throw new EvaluationException(e.getMessage(), e);
        }
        ApplicationSpace space = readSpace(module, behaviour, option);
        return new Recording(folder, module, space, truth);
    }

    /** Whether {@code file} is an application log (lines of at least five fields) rather than labels (two). */
    private static boolean isApplicationLog(Path file) throws EvaluationException {
        try (Stream<String> lines = Files.lines(file)) {
            return lines.filter(l -> !l.isBlank() && !l.startsWith("#")).findFirst()
                    .map(l -> l.split("\t", -1).length >= 5).orElse(false);
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new EvaluationException(file + ": " + e.getMessage(), e);
        }
    }

    private static ApplicationSpace readSpace(Path module, String behaviour, String option) throws EvaluationException {
        try {
            ApplicationSpacesModule asm = readModule(module);
            ApplicationSpace s = asm.getApplicationSpace(behaviour);
            if (s == null) {
                throw new EvaluationException(option + " " + module + ": no ApplicationSpace '" + behaviour + "' (it holds "
                        + asm.getApplicationSpaceIDs() + ")");
            }
            return s;
        } catch (RuntimeException e) {
            throw new EvaluationException(option + " " + module + ": " + e.getMessage(), e);
        }
    }

    /** The ApplicationSpacesModule stored at {@code module}, in memory (nothing is written there). */
    static ApplicationSpacesModule readModule(Path module) {
        Map<String, String> p = new LinkedHashMap<>();
        p.put("ModuleLocationReader", module.toString());
        p.put("MediatypeReader", "filesystem");
        p.put("ApplicationSpacesModuleReaderPackage", "DEFAULT");
        return new ApplicationSpacesModule(ParameterProvider.of(p, "AffordanceEvaluation"));
    }

    private static BehaviourAffordances stored(Path store, String behaviour) throws EvaluationException {
        try (AffordanceDatabase db = AffordanceDatabase.openForReading(DatabaseLocation.sqlite(store))) {
            BehaviourAffordances b = db.get(behaviour);
            if (b == null) {
                throw new EvaluationException("--store " + store + ": no behaviour '" + behaviour + "' (it holds "
                        + db.behaviours() + ")");
            }
            return b;
        } catch (RepositoryException e) {
            throw new EvaluationException("--store " + store + ": " + e.getMessage(), e);
        }
    }

    /** The project folder: the working directory, or the one named by the system property {@code macs.home}. */
    static Path projectFolder() {
        String home = System.getProperty("macs.home");
        return home != null ? Path.of(home) : Path.of("");
    }

    /** The learning modules of a deployment, created here from their config files. */
    record Learning(Path deployment, PartitioningModule partitioning, List<RelevantSensorChannelExtractionModule> extractors,
            List<EventCharacterisationModule> characterisers, SortedSet<String> ignoredCueChannels) {

        static Learning of(Path deploymentFile) throws EvaluationException {
            Deployment d;
            try {
                d = DeploymentReader.read(deploymentFile);
            } catch (ModuleConfigException e) {
                throw new EvaluationException(e.getMessage(), e);
            }
            PartitioningModule partitioning = null;
            List<RelevantSensorChannelExtractionModule> extractors = new ArrayList<>();
            List<EventCharacterisationModule> characterisers = new ArrayList<>();
            TreeSet<String> ignored = new TreeSet<>();
            for (Deployment.Process p : d.processes()) {
                if (!(p instanceof Deployment.Module m)) {
                    continue;
                }
                ModuleConfig c = m.config();
                try {
                    if (c.type().equals(PartitioningModule.class.getName())) {
                        if (partitioning != null) {
                            throw new EvaluationException(deploymentFile + ": two PartitioningModules; the evaluation "
                                    + "learns with one");
                        }
                        partitioning = new PartitioningModule(c.parameters());
                    } else if (c.type().equals(RelevantSensorChannelExtractionModule.class.getName())) {
                        RelevantSensorChannelExtractionModule e = new RelevantSensorChannelExtractionModule(c.parameters());
                        extractors.add(e);
                        if (e.getType() == ChannelExtractor.Type.CUE) {
                            ignored.addAll(RelevantSensorChannelExtractionModule.IGNORED_CUE_CHANNELS.find(c.parameters())
                                    .orElse(List.of()));
                        }
                    } else if (c.type().equals(EventCharacterisationModule.class.getName())) {
                        characterisers.add(new EventCharacterisationModule(c.parameters()));
                    }
                } catch (RuntimeException e) {
                    throw new EvaluationException(c.file() + ": " + e.getMessage(), e);
                }
            }
            if (partitioning == null) {
                throw new EvaluationException(deploymentFile + ": no PartitioningModule to learn with");
            }
            return new Learning(deploymentFile, partitioning, extractors, characterisers, ignored);
        }

        /** Learns {@code behaviour}'s affordances from the module at {@code module}, as the deployment would. */
        BehaviourAffordances learn(Path module, String behaviour, List<String> notes) throws EvaluationException {
            try {
                ApplicationSpacesModule asm = readModule(module);
                partitioning.partition(asm, behaviour);
                String pName = partitioning.getID();
                for (RelevantSensorChannelExtractionModule e : extractors) {
                    e.extractRelevantSensorChannels(asm, behaviour, pName);
                }
                for (EventCharacterisationModule c : characterisers) {
                    for (RelevantSensorChannelExtractionModule e : extractors) {
                        c.characteriseEvents(asm, behaviour, pName, e.getID());
                    }
                }
                ApplicationSpace space = asm.getApplicationSpace(behaviour);
                space.getEventCharacterisers().forEach((n, c) -> c.getNotes().forEach(x -> notes.add(n + ": " + x)));
                return DataSupplyControl.affordancesOf(space, pName, asm.getID());
            } catch (RemoteException | RuntimeException e) {
                throw new EvaluationException("learning from " + module + " with " + deployment + ": " + e.getMessage(), e);
            }
        }
    }

    // ---- output

    static String text(Result r) {
        StringBuilder b = new StringBuilder();
        b.append("behaviour ").append(r.behaviour()).append(": learned from ").append(r.trainedOn()).append(" (")
                .append(r.trainSets()).append(" labelled TrajectorySets, ").append(r.dsgs()).append(" DSGs), foreseen for ")
                .append(r.testedOn()).append(" (").append(r.testSets()).append(" TrajectorySets)\n\n");
        b.append("partitions (training): class\tsets\tbest DSG\tits sets\tJaccard\n");
        for (PartitionQuality q : r.partitions()) {
            b.append("  ").append(q.truthClass()).append('\t').append(q.sets()).append('\t')
                    .append(q.dsg() < 0 ? "-" : Integer.toString(q.dsg())).append('\t').append(q.dsgSets()).append('\t')
                    .append(f(q.jaccard())).append('\n');
        }
        b.append("DSGs (training; named by the majority of their sets):\n");
        r.dsgDescriptions().forEach(d -> b.append("  ").append(d).append('\n'));
        for (Answerer a : r.answerers()) {
            ClassScores s = a.scores();
            b.append('\n').append(a.name());
            if (!a.channels().isEmpty()) {
                b.append(" (").append(String.join(", ", a.channels())).append(')');
            }
            b.append(": accuracy ").append(f(s.accuracy())).append(", macro-F1 ").append(f(s.macroF1())).append('\n');
            b.append("  class\tsets\tprecision\trecall\tF1\n");
            s.perClass().forEach((c, x) -> b.append("  ").append(c).append('\t').append(x.support()).append('\t')
                    .append(f(x.precision())).append('\t').append(f(x.recall())).append('\t').append(f(x.f1())).append('\n'));
            List<String> columns = new ArrayList<>(s.classes());
            columns.addAll(s.predicted());
            b.append("  confusion (rows: truth, columns: predicted)\t").append(String.join("\t", columns)).append('\n');
            for (String t : s.classes()) {
                b.append("  ").append(t);
                for (String p : columns) {
                    b.append('\t').append(s.count(t, p));
                }
                b.append('\n');
            }
        }
        b.append("\nsummary: macro-F1");
        for (Answerer a : r.answerers()) {
            b.append("  ").append(a.name()).append(' ').append(f(a.scores().macroF1()));
        }
        b.append("\nunknown situations: ").append(r.unknown()).append(" of ").append(r.testSets()).append("; answered by ")
                .append(r.methods()).append('\n');
        if (!r.wrong().isEmpty()) {
            b.append("foreseen wrong (").append(r.wrong().size()).append("):\n");
            r.wrong().stream().limit(40).forEach(n -> b.append("  ").append(n).append('\n'));
        }
        if (!r.notes().isEmpty()) {
            b.append("notes:\n");
            r.notes().stream().limit(30).forEach(n -> b.append("  ").append(n).append('\n'));
            if (r.notes().size() > 30) {
                b.append("  … ").append(r.notes().size() - 30).append(" more\n");
            }
        }
        return b.toString();
    }

    private static String f(double v) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%.3f", v);
    }

    static String json(Result r) {
        StringBuilder b = new StringBuilder("{");
        b.append("\"behaviour\":").append(q(r.behaviour())).append(",\"trainedOn\":").append(q(r.trainedOn()))
                .append(",\"trainSets\":").append(r.trainSets()).append(",\"dsgs\":").append(r.dsgs())
                .append(",\"testedOn\":").append(q(r.testedOn())).append(",\"testSets\":").append(r.testSets())
                .append(",\"unknown\":").append(r.unknown()).append(",\"partitions\":[");
        for (int i = 0; i < r.partitions().size(); i++) {
            PartitionQuality p = r.partitions().get(i);
            b.append(i == 0 ? "" : ",").append("{\"class\":").append(q(p.truthClass())).append(",\"sets\":").append(p.sets())
                    .append(",\"dsg\":").append(p.dsg()).append(",\"dsgSets\":").append(p.dsgSets()).append(",\"jaccard\":")
                    .append(n(p.jaccard())).append('}');
        }
        b.append("],\"answerers\":[");
        for (int i = 0; i < r.answerers().size(); i++) {
            Answerer a = r.answerers().get(i);
            ClassScores s = a.scores();
            b.append(i == 0 ? "" : ",").append("{\"name\":").append(q(a.name())).append(",\"channels\":[");
            for (int k = 0; k < a.channels().size(); k++) {
                b.append(k == 0 ? "" : ",").append(q(a.channels().get(k)));
            }
            b.append("],\"accuracy\":").append(n(s.accuracy())).append(",\"macroF1\":").append(n(s.macroF1()))
                    .append(",\"classes\":{");
            int k = 0;
            for (Map.Entry<String, ClassScores.Score> e : s.perClass().entrySet()) {
                ClassScores.Score x = e.getValue();
                b.append(k++ == 0 ? "" : ",").append(q(e.getKey())).append(":{\"sets\":").append(x.support())
                        .append(",\"predicted\":").append(x.predicted()).append(",\"precision\":").append(n(x.precision()))
                        .append(",\"recall\":").append(n(x.recall())).append(",\"f1\":").append(n(x.f1())).append('}');
            }
            b.append("},\"confusion\":{");
            k = 0;
            for (Map.Entry<String, Map<String, Integer>> e : s.confusion().entrySet()) {
                b.append(k++ == 0 ? "" : ",").append(q(e.getKey())).append(":{");
                int m = 0;
                for (Map.Entry<String, Integer> c : e.getValue().entrySet()) {
                    b.append(m++ == 0 ? "" : ",").append(q(c.getKey())).append(':').append(c.getValue());
                }
                b.append('}');
            }
            b.append("}}");
        }
        b.append("],\"notes\":[");
        for (int i = 0; i < r.notes().size(); i++) {
            b.append(i == 0 ? "" : ",").append(q(r.notes().get(i)));
        }
        return b.append("]}\n").toString();
    }

    private static String n(double v) {
        return Double.isFinite(v) ? Double.toString(v) : "null";
    }

    private static String q(String s) {
        StringBuilder b = new StringBuilder("\"");
        for (char c : s.toCharArray()) {
            switch (c) {
                case '"' -> b.append("\\\"");
                case '\\' -> b.append("\\\\");
                case '\n' -> b.append("\\n");
                case '\t' -> b.append("\\t");
                default -> {
                    if (c < 0x20) {
                        b.append(String.format("\\u%04x", (int) c));
                    } else {
                        b.append(c);
                    }
                }
            }
        }
        return b.append('"').toString();
    }
}
