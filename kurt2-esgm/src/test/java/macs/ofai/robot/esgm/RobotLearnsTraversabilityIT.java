package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.EventCharacterisationModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.RelevantSensorChannelExtractionModule;
import macs.ofai.learning.modules.learningcontrol.DataSupplyControl;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.AffordanceQuery;
import macs.ofai.learning.modules.repository.AffordanceRepresentationRepository;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;
import macs.ofai.robot.kurt2.behaviour.Behaviour;
import macs.ofai.robot.kurt2.world.Kurt2Physics;
import macs.ofai.robot.kurt2.world.World;
import macs.ofai.tools.ParameterProvider;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The robot learns traversability by itself: the simulated Kurt2 explores the traversability
 * world in simulated time; the robot's ESGM serves its sensor streams and behaviour state over
 * IIOP; the real BehaviourMonitoringModuleESGM records every application as a TrajectorySet into a
 * real ApplicationSpacesModule over RMI; the real PartitioningModule (GraphPartitioner, POST)
 * partitions the drive-forward applications, the real RelevantSensorChannelExtractionModule (CUE)
 * names the cue channels, the real EventCharacterisationModule learns the cue events, a real
 * repository stores them. Every class of the simulator's ground truth (free, blocked, pushed a
 * carton, and traversable), which the learning never sees, must have a DSG of Jaccard index 0.95,
 * or be learned as outcomes of its own (DSGs of its sets only holding 95 % of them: pushes of
 * different lengths);
 * then the stored affordances foresee a held-out recording of another seed from another start pose
 * ({@code bin/affordances evaluate}, scored beside the majority answer and 1-NN:
 * {@link HeldOutEvaluation}), and the planner's command ({@code AffordanceQuery --store DIR predict
 * BEHAVIOUR --cues FOLDER...}) gives the same answers from the pre-application trajectories alone.
 */
class RobotLearnsTraversabilityIT {
    static final Path WORLD = Path.of(System.getProperty("macs.root", "..")).resolve("kurt2-jni/worlds/traversability.world");
    static final int TRAINING = 300;
    /** The held-out recording: another seed, another start pose, this many drive-forward applications. */
    static final int HELD_OUT = 150;
    static final long HELD_OUT_SEED = 3;
    static final double[] HELD_OUT_START = {2.0, 6.0, Math.toRadians(-45)};
    static final Path ROOT = Path.of(System.getProperty("macs.root", "..")).toAbsolutePath().normalize();
    static final long SEED = 2;
    static final String SPACE = Behaviour.DriveForward.NAME;
    /** The training sets' space, in the learner's ApplicationSpacesModule. */
    static final String TRAINING_SPACE = SPACE;
    /** Free or pushed: the base got through. */
    static final String TRAVERSABLE = "TRAVERSABLE";
    /** The channels of the base's own action: DSGs without one (a wall beside the path, the pose) are not outcomes. */
    static final String ACTION_CHANNELS = String.join(", ", RobotStreams.BUMPERS, RobotStreams.SAFETY_STOP,
            RobotStreams.CURRENT_LEFT,
            RobotStreams.CURRENT_RIGHT, RobotStreams.WHEEL_SPEED_LEFT, RobotStreams.WHEEL_SPEED_RIGHT);

    @Test
    @Timeout(1800)
    void partitionsCuesAndPredictionsAgreeWithTheWorld(@TempDir Path dir) throws Exception {
        int port = EsgmSimulator.freePort("127.0.0.1");
        Registry registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        // kurt2.recording=DIR keeps what the robot recorded (an ApplicationSpacesModule) for a look afterwards.
        Path store = Path.of(System.getProperty("kurt2.recording", dir.resolve("asm").toString()));
        ApplicationSpacesModule asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "robot",
                "ModuleLocationWriter", store.toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"), "ApplicationSpacesModule"));
        registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
        String asmUrl = "//127.0.0.1:" + port + "/ApplicationSpacesModule";
        // The learner's module holds the training sets only (in memory: the recording is on disk already).
        ApplicationSpacesModule learner = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "learner"),
                "LearnerApplicationSpacesModule"));
        registry.rebind("LearnerApplicationSpacesModule", RmiEndpoints.export(learner, "127.0.0.1"));
        try {
            learn(RmiEndpoints.ModuleURL.parse(asmUrl).lookup(ApplicationSpacesModuleInterface.class), asmUrl,
                    RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/LearnerApplicationSpacesModule")
                            .lookup(ApplicationSpacesModuleInterface.class), dir);
        } finally {
            UnicastRemoteObject.unexportObject(learner, true);
            learner.stopModule();
            UnicastRemoteObject.unexportObject(asm, true);
            asm.stopModule();
            UnicastRemoteObject.unexportObject(registry, true);
        }
    }

    private static void learn(ApplicationSpacesModuleInterface stub, String asmUrl, ApplicationSpacesModuleInterface learner,
            Path dir) throws Exception {
        List<SimulatedRobot.Applied> drives;
        long wall0 = System.nanoTime();
        long simulated;
        try (SimulatedRobot robot = SimulatedRobot.inProcess(World.read(WORLD), SEED, 30_000, System.currentTimeMillis())
                .maxBacklog(2_000);
                RobotEsgmServer server = RobotEsgmServer.start(robot.esgm(), "127.0.0.1", 0)) {
            BehaviourMonitoringModuleESGM monitor = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                    Kurt2Record.monitorParameters(server.corbaloc(), asmUrl), "BehaviourMonitoringModule"));
            try {
                assertTrue(robot.run(() -> robot.applied(SPACE) >= TRAINING, 6 * 3600_000L, 0),
                        "the robot did not apply drive-forward " + TRAINING + " times in 6 h");
                robot.runFor(3000, 0); // the last post-application phase
                simulated = robot.loop().steps() * 10;
                long deadline = System.currentTimeMillis() + 300_000;
                while (stub.getNumberOfTrajectorySets(SPACE) < TRAINING && System.currentTimeMillis() < deadline) {
                    Thread.sleep(100);
                }
                assertEquals(List.of(), monitor.getWarnings(), "the monitor's warnings");
            } finally {
                monitor.stopModule();
            }
            drives = robot.applied().stream().filter(a -> a.application().behaviour() instanceof Behaviour.DriveForward)
                    .toList();
            System.out.printf(Locale.ROOT, "robot: %d applications, %d of drive-forward, %.0f s simulated in %.0f s (%.0fx), "
                    + "%d ESGM frames a stream, escapes %d%n", robot.applied().size(), drives.size(), simulated / 1000.0,
                    (System.nanoTime() - wall0) / 1e9, simulated / ((System.nanoTime() - wall0) / 1e6), robot.esgm().frames(),
                    robot.policy().escapes());
        }
        ApplicationSpace recorded = stub.getApplicationSpace(SPACE);
        assertTrue(recorded.size() >= TRAINING, recorded.size() + " drive-forward sets recorded");
        // The ground truth of every recorded set, by its begin and end of application (the driver's clock).
        Map<String, Kurt2Physics.Outcome> truth = new HashMap<>();
        for (TrajectorySet s : recorded.getTrajectorySets()) {
            SimulatedRobot.Applied a = drives.stream().filter(d -> Math.abs(d.application().beginMillis()
                    - s.getBeginOfApplication()) <= RobotStreams.PERIOD_MS).findFirst().orElseThrow(
                    () -> new AssertionError("no drive-forward began at " + s.getBeginOfApplication()));
            truth.put(s.getID(), a.truth());
        }
        List<TrajectorySet> ordered = new ArrayList<>(recorded.getTrajectorySets());
        ordered.sort(java.util.Comparator.comparing(TrajectorySet::getID));
        List<TrajectorySet> training = ordered.subList(0, TRAINING);
        long copied = System.nanoTime();
        for (TrajectorySet s : training) {
            learner.addTrajectorySet(TRAINING_SPACE, s);
        }
        System.out.printf(Locale.ROOT, "the training sets copied to the learner in %.0f s%n",
                (System.nanoTime() - copied) / 1e9);

        // Partitioning over RMI, as the PartitioningControlModule would ask for it.
        PartitioningModule partitioning = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", GraphPartitioner.class.getName(), "ActionRelatedChannels", ACTION_CHANNELS), "GraphPartitioner"));
        long partitioned = System.nanoTime();
        Partitioner partitioner = partitioning.partition(learner, TRAINING_SPACE);
        System.out.printf(Locale.ROOT, "partitioned %d sets in %.0f s%n", TRAINING, (System.nanoTime() - partitioned) / 1e9);
        ApplicationSpace trainingSpace = learner.getApplicationSpace(TRAINING_SPACE);
        Map<Integer, Map<Kurt2Physics.Outcome, Integer>> byPartition = new TreeMap<>();
        for (TrajectorySet s : trainingSpace.getTrajectorySets()) {
            byPartition.computeIfAbsent(partitioner.partitionOf(s), k -> new EnumMap<>(Kurt2Physics.Outcome.class))
                    .merge(truth.get(s.getID()), 1, Integer::sum);
        }
        // Each set's partition (the smallest DSG it fulfils, DESIGN 7) stands for the outcome most of
        // its sets had; the agreement is the share of sets whose partition stands for their own outcome.
        Map<Integer, Kurt2Physics.Outcome> label = new HashMap<>();
        int agree = 0;
        for (var e : byPartition.entrySet()) {
            var majority = e.getValue().entrySet().stream().max(Map.Entry.comparingByValue()).orElseThrow();
            label.put(e.getKey(), majority.getKey());
            if (e.getKey() >= 0) {
                agree += majority.getValue();
            }
        }
        double agreement = agree / (double) TRAINING;
        System.out.printf(Locale.ROOT, "partitions (learned partition: ground truth counts): %s; agreement %.3f%n",
                byPartition, agreement);
        // (printed only: a singleton partition is always pure, so this share hides unlearned classes; the
        // Jaccard index of each class's best DSG below is what counts)
        // Every outcome, and traversable (free or pushed), is a DSG of its own: the DSG closest to its
        // sets (Jaccard index) shares at least 95 % of their union.
        Map<String, Set<String>> truthSets = new TreeMap<>();
        for (TrajectorySet s : trainingSpace.getTrajectorySets()) {
            Kurt2Physics.Outcome o = truth.get(s.getID());
            truthSets.computeIfAbsent(o.name(), k -> new java.util.TreeSet<>()).add(s.getID());
            if (o != Kurt2Physics.Outcome.BLOCKED) {
                truthSets.computeIfAbsent(TRAVERSABLE, k -> new java.util.TreeSet<>()).add(s.getID());
            }
        }
        Map<String, Integer> dsgOf = new TreeMap<>();
        for (var t : truthSets.entrySet()) {
            double best = -1;
            for (int q = 0; q < partitioner.getNumberOfPartitions(); q++) {
                Set<String> members = partitioner.getMembers(q);
                long both = members.stream().filter(t.getValue()::contains).count();
                double jaccard = both / (double) (members.size() + t.getValue().size() - both);
                if (jaccard > best) {
                    best = jaccard;
                    dsgOf.put(t.getKey(), q);
                }
            }
            // Learned: one DSG holds the class (Jaccard 0.95), or the class is learned as several outcomes of
            // its own (pushes of different lengths): the DSGs whose sets are all of the class hold 95 % of it.
            Set<String> covered = new java.util.TreeSet<>();
            for (int q = 0; q < partitioner.getNumberOfPartitions(); q++) {
                Set<String> members = partitioner.getMembers(q);
                if (members.size() >= 2 && t.getValue().containsAll(members)) {
                    covered.addAll(members);
                }
            }
            double share = covered.size() / (double) t.getValue().size();
            System.out.printf(Locale.ROOT, "%s (%d sets): the best DSG %d, Jaccard %.3f; pure DSGs of it hold %.3f%n",
                    t.getKey(), t.getValue().size(), dsgOf.get(t.getKey()), best, share);
            assertTrue(best >= 0.95 || share >= 0.95, "no DSG stands for " + t.getKey() + " (" + t.getValue().size()
                    + " sets): the closest, " + dsgOf.get(t.getKey()) + ", has Jaccard index " + best
                    + "; its pure DSGs hold " + share);
        }
        for (int q = 0; q < partitioner.getNumberOfPartitions(); q++) {
            int dsg = q;
            String what = dsgOf.entrySet().stream().filter(e -> e.getValue() == dsg).map(Map.Entry::getKey).toList().toString();
            System.out.println("DSG " + q + ": " + partitioner.getMembers(q).size() + " sets " + what + ", channels "
                    + partitioner.getRelevantChannels(q));
        }

        // The cue channels, by the real RelevantSensorChannelExtractionModule (CUE, DISCRIMINATIVE, as
        // config/RelevantSensorChannelExtractionModuleCue.xml: the odometry pose is never a cue).
        RelevantSensorChannelExtractionModule extraction = new RelevantSensorChannelExtractionModule(ParameterProvider.of(
                Map.of("Type", "CUE", "ChannelExtractor", "macs.ofai.learning.channelExtraction.GraphChannelExtractor",
                        "IgnoredCueChannels", String.join(", ", RobotStreams.ODOMETRY_X, RobotStreams.ODOMETRY_Y,
                                RobotStreams.ODOMETRY_THETA)), "RelevantSensorChannelExtractionModuleCue"));
        long extracted = System.nanoTime();
        ChannelExtractor cues = extraction.extractRelevantSensorChannels(learner, TRAINING_SPACE, "GraphPartitioner");
        System.out.printf(Locale.ROOT, "cue channels extracted in %.0f s%n", (System.nanoTime() - extracted) / 1e9);
        Map<String, Set<String>> cueChannels = new TreeMap<>();
        Set<String> named = new java.util.TreeSet<>();
        for (int q = 0; q < cues.getNumberOfPartitions(); q++) {
            named.addAll(cues.getRelevantChannels(q));
        }
        dsgOf.forEach((o, q) -> cueChannels.put(o, cues.getRelevantChannels(q)));
        System.out.println("cue channels of the outcomes' DSGs: " + cueChannels + "; named for any DSG: " + named);
        Set<String> front = Set.of(RobotStreams.ULTRASOUND_FRONT, "IR left front", "IR right front");
        assertTrue(named.containsAll(front), "the cue extraction names " + named + ", not all front range sensors " + front);
        for (Kurt2Physics.Outcome o : Kurt2Physics.Outcome.values()) {
            assertTrue(!cueChannels.get(o.name()).isEmpty(), "every outcome's DSG has cue channels: " + cueChannels);
        }

        // The events characterised with trajectory prototypes (as the deployment's
        // EventCharacterisationModule does) and stored in a real repository as DataSupplyControl
        // transfers them.
        long characterised = System.nanoTime();
        new EventCharacterisationModule(ParameterProvider.of(Map.of("EventCharacteriser",
                PrototypeEventCharacteriser.class.getName()), "EventCharacteriserModule"))
                .characteriseEvents(learner, TRAINING_SPACE, "GraphPartitioner", extraction.getID());
        BehaviourAffordances entry = DataSupplyControl.affordancesOf(learner.getApplicationSpace(TRAINING_SPACE),
                "GraphPartitioner", "learner");
        Path repository = dir.resolve("repository");
        AffordanceRepresentationRepository repo = new AffordanceRepresentationRepository(ParameterProvider.of(
                Map.of("RepositoryLocation", repository.toString()), "AffordanceRepresentationRepository"));
        try {
            repo.putBehaviourAffordances(entry);
        } finally {
            repo.close();
        }

        // Held-out: a recording of another seed from another start pose (Kurt2Record, as the
        // deployment records), foreseen by the stored affordances and scored by bin/affordances
        // evaluate against the simulator's truth, beside the majority answer and 1-NN.
        Path heldOutRecording = dir.resolve("held-out");
        Kurt2Record.record(new Kurt2Record.Settings(WORLD, heldOutRecording, HELD_OUT_SEED, HELD_OUT, HELD_OUT_START));
        // The training sets as a module of their own, with their truth, for the partitions' Jaccard and the baselines.
        Path trainingModule = dir.resolve("training");
        ApplicationSpacesModule copy = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "training",
                "ModuleLocationWriter", trainingModule.toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT", "PersistEachTrajectorySet", "false"), "Training"));
        for (TrajectorySet s : training) {
            copy.addTrajectorySet(SPACE, s);
        }
        copy.stopModule();
        Path labels = dir.resolve("training-labels.tsv");
        StringBuilder lines = new StringBuilder();
        for (TrajectorySet s : training) {
            lines.append(s.getID()).append('\t').append(truth.get(s.getID())).append('\n');
        }
        java.nio.file.Files.writeString(labels, lines);
        Map<String, Object> scored = HeldOutEvaluation.run(List.of("--store", repository.toString(), "--train",
                trainingModule.toString(), "--train-labels", labels.toString(), "--test", heldOutRecording.toString(),
                "--deployment", ROOT.resolve("config/deployments/kurt2-sim.xml").toString()));
        System.out.println("held-out (seed " + HELD_OUT_SEED + ", another start): " + HeldOutEvaluation.summary(scored));
        HeldOutEvaluation.assertForesees(scored, HeldOutEvaluation.RECALL, false); // partitions checked above

        // The planner's command answers as the evaluation foresaw: AffordanceQuery --store DIR predict
        // BEHAVIOUR --cues FOLDER... on the first held-out sets, written with their pre-application
        // trajectories only (nothing after the begin of application goes in).
        ApplicationSpace heldOutSpace = new ApplicationSpacesModule(ParameterProvider.of(Map.of(
                "ModuleLocationReader", heldOutRecording.resolve("kurt2").toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"), "HeldOut")).getApplicationSpace(SPACE);
        List<TrajectorySet> asked = new ArrayList<>(heldOutSpace.getTrajectorySets());
        asked.sort(java.util.Comparator.comparing(TrajectorySet::getID));
        asked = asked.subList(0, 20);
        Path cueFolders = dir.resolve("held-out cues");
        Map<String, TrajectorySet> byFolder = new HashMap<>();
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), AffordanceQuery.class.getName(), "--store",
                repository.toString(), "predict", TRAINING_SPACE, "--cues"));
        GenericTrajectoryXMLFileWriter writer = new GenericTrajectoryXMLFileWriter();
        for (TrajectorySet s : asked) {
            Path folder = cueFolders.resolve(String.format(Locale.ROOT, "pose-%03d", byFolder.size()));
            int c = 0;
            for (GenericTrajectory<?> t : s.getTrajectories()) {
                Path file = folder.resolve("trajectory-" + c++).resolve(GenericTrajectoryXMLFileWriter.FILE_NAME);
                java.nio.file.Files.createDirectories(file.getParent());
                writer.writeFile(t.getPreApplicationTrajectory(), file);
            }
            byFolder.put(folder.toString(), s);
            command.add(folder.toString());
        }
        Process query = new ProcessBuilder(command).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        List<String> answer = new String(query.getInputStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8)
                .lines().toList();
        assertEquals(0, query.waitFor(), "AffordanceQuery predict --cues: " + answer);
        assertEquals("cues\toutcome_event\tconfidence\tsupport\tcue_event\tcue_distance\toutcomes\tmethod", answer.get(0));
        for (String line : answer.subList(1, answer.size())) {
            String[] f = line.split("\t");
            TrajectorySet s = byFolder.remove(f[0]);
            assertTrue(s != null, "an answer for no folder asked, or twice: " + line);
            var p = macs.ofai.learning.modules.repository.CuePrediction.of(entry, s, s.getID());
            assertEquals(p.unknown() ? "unknown" : p.outcome().event(), f[1], "the command and the evaluation: " + line);
            assertEquals(String.format(Locale.ROOT, "%.3f", p.confidence()), f[2], line);
        }
        assertEquals(Map.of(), byFolder, "held-out poses without an answer");
        System.out.println("the first answers:\n" + String.join("\n", answer.subList(0, Math.min(4, answer.size()))));

        // The picture: where each training application began, coloured by its learned partition.
        WorldPicture picture = new WorldPicture(World.read(WORLD));
        Map<String, SimulatedRobot.Applied> byID = new HashMap<>();
        for (TrajectorySet s : training) {
            byID.put(s.getID(), drives.stream().filter(d -> Math.abs(d.application().beginMillis()
                    - s.getBeginOfApplication()) <= RobotStreams.PERIOD_MS).findFirst().orElseThrow());
        }
        Map<Kurt2Physics.Outcome, List<Integer>> partitionsOf = new EnumMap<>(Kurt2Physics.Outcome.class);
        label.forEach((q, o) -> {
            if (q >= 0) {
                partitionsOf.computeIfAbsent(o, k -> new ArrayList<>()).add(q);
            }
        });
        for (TrajectorySet s : trainingSpace.getTrajectorySets()) {
            int q = partitioner.partitionOf(s);
            SimulatedRobot.Applied a = byID.get(s.getID());
            Kurt2Physics.Outcome o = label.get(q);
            picture.mark(a.truePose().x(), a.truePose().y(), a.truePose().theta(), q < 0 ? "in no partition"
                    : o.name().toLowerCase(Locale.ROOT) + ": learned partition" + (partitionsOf.get(o).size() > 1 ? "s " : " ")
                    + partitionsOf.get(o).stream().sorted().map(String::valueOf).collect(java.util.stream.Collectors.joining(", ")));
        }
        Path png = Path.of(System.getProperty("kurt2.picture", "target/traversability-partitions.png"));
        picture.write(png, 60);
        System.out.println("picture of the learned partitions: " + png.toAbsolutePath());
    }
}
