package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileReader;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.Affordance;
import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.AffordanceDatabase;
import macs.ofai.learning.modules.repository.DatabaseLocation;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.OutcomePrediction;
import macs.ofai.learning.modules.repository.RepositoryStatus;
import macs.ofai.learning.modules.repository.SchemaMigrations;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.PartitioningControlModule;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * The whole architecture as separate JVMs started through ModuleManager from the project's
 * config/ files (spec 3): registry, ApplicationSpacesModule, PartitioningModule and its
 * counter-based control, the OUTCOME and CUE channel extractors and their control, the
 * characterisation pair, the repository and DataSupplyControl. A client adds the demo's
 * TrajectorySets over RMI; at the Threshold-th the pipeline runs by itself; the results are read
 * over RMI and in the repository (also by its command, and by sqlite3 or psql, clients we did not
 * write); stopping every process (ENTER, SIGTERM) writes the module, and a restart reads it back
 * equal. Run twice: with the repository on SQLite (the shipped config) and on a real PostgreSQL
 * server started by the test (the config pointed at it, the password in a file).
 */
class ArchitectureIT {

    @TempDir
    Path dir;

    private ModuleProcesses procs;

    @AfterEach
    void stopAll() {
        if (procs != null) {
            procs.close();
        }
    }

    private static final String[] PIPELINE = {
        "PartitioningModule.xml", "PartitioningControlModuleCounterBased.xml",
        "RelevantSensorChannelExtractionModule.xml", "RelevantSensorChannelExtractionModuleCue.xml",
        "RelevantSensorChannelExtractionControlModuleBasic.xml", "EventCharacterisationModule.xml",
        "EventCharacteriserControlModulePrototype.xml", "AffordanceRepresentationRepository.xml",
        "DataSupplyControl.xml"};

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void learnsByItselfAndSurvivesARestart(TestDatabase kind) throws Exception {
        Workspace.create(dir);
        DatabaseLocation database = Workspace.repositoryDatabase(dir, kind);
        procs = new ModuleProcesses(dir.resolve("logs"));
        ModuleProcesses.Launched registry = procs.startRegistry();
        ModuleProcesses.Launched asm = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml"));
        List<ModuleProcesses.Launched> pipeline = new ArrayList<>();
        for (String c : PIPELINE) {
            pipeline.add(procs.launch(c.replace(".xml", ""), macs.ofai.learning.modules.management.ModuleManager.class
                    .getName(), Workspace.config(dir, c).toString()));
        }
        for (ModuleProcesses.Launched l : pipeline) {
            ModuleProcesses.awaitOutput(l, "bound //", Duration.ofSeconds(90));
        }
        int port = procs.port();
        ApplicationSpacesModuleInterface module = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        PartitioningControlModule control = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port
                + "/PartitioningControlModule").lookup(PartitioningControlModule.class);
        assertEquals("learned", module.getID());

        ApplicationSpace demo = DemoData.actionA();
        List<TrajectorySet> sets = demo.getTrajectorySetList();
        for (int i = 0; i < 3; i++) {
            module.addTrajectorySet(DemoData.SPACE, sets.get(i));
        }
        // three sets are below the Threshold (4) of config/PartitioningControlModuleCounterBased.xml:
        // two check intervals later nothing was partitioned
        Thread.sleep(2500);
        assertTrue(module.getStatus(DemoData.SPACE).partitioners().isEmpty(),
                "partitioned before the Threshold: " + procs.allOutput());
        assertEquals(0, control.getNumberOfPartitionings(DemoData.SPACE));

        module.addTrajectorySet(DemoData.SPACE, sets.get(3));
        long t0 = System.nanoTime();
        ModuleProcesses.await("the GraphPartitioner", Duration.ofSeconds(60),
                () -> call(() -> module.getPartitioner(DemoData.SPACE, "GraphPartitioner") != null));
        long partitionedMillis = (System.nanoTime() - t0) / 1_000_000;
        System.out.println("ArchitectureIT: Threshold-th add to DSGs available: " + partitionedMillis + " ms");

        Partitioner p = module.getPartitioner(DemoData.SPACE, "GraphPartitioner");
        assertEquals(2, p.getNumberOfPartitions(), "DESIGN 8: the demo gives two DSGs");
        Set<Set<String>> partitions = new java.util.HashSet<>();
        for (int k = 0; k < 2; k++) {
            partitions.add(new TreeSet<>(p.getMembers(k)));
        }
        assertEquals(Set.of(Set.of("ts00", "ts01"), Set.of("ts02", "ts03")), partitions);
        // the control module counts once partition() has returned, a moment after the Partitioner is stored
        ModuleProcesses.await("the control module's count", Duration.ofSeconds(30),
                () -> call(() -> control.getNumberOfPartitionings(DemoData.SPACE) == 1));

        ModuleProcesses.await("both ChannelExtractors", Duration.ofSeconds(60), () -> call(() ->
                module.getStatus(DemoData.SPACE).channelExtractors().keySet().equals(Set.of(
                        "RelevantSensorChannelExtractionModule", "RelevantSensorChannelExtractionModuleCue"))));
        ChannelExtractor outcome = module.getChannelExtractor(DemoData.SPACE, "RelevantSensorChannelExtractionModule");
        assertEquals(ChannelExtractor.Type.OUTCOME, outcome.getType());
        Set<String> relevant = new TreeSet<>();
        for (int k = 0; k < outcome.getNumberOfPartitions(); k++) {
            relevant.addAll(outcome.getRelevantChannels(k));
        }
        assertEquals(Set.of("Channel A", "Index Channel"), relevant, "spec 5.5: the demo's relevant channels");

        ModuleProcesses.await("both EventCharacterisers", Duration.ofSeconds(60), () -> call(() ->
                module.getStatus(DemoData.SPACE).eventCharacterisers().size() == 2));
        assertNotNull(module.getEventCharacteriser(DemoData.SPACE,
                "EventCharacteriserModule-RelevantSensorChannelExtractionModule"));

        AffordanceRepresentationRepositoryInterface repo = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port
                + "/AffordanceRepresentationRepository").lookup(AffordanceRepresentationRepositoryInterface.class);
        ModuleProcesses.await("the affordances of Action A with characterisers", Duration.ofSeconds(60), () -> call(() -> {
            BehaviourAffordances b = repo.getBehaviourAffordances(DemoData.SPACE);
            return b != null && b.characterisers().size() == 2;
        }));
        List<Affordance> affordances = repo.getAffordances(DemoData.SPACE);
        assertEquals(2, affordances.size(), affordances.toString());
        for (Affordance a : affordances) {
            assertEquals(2, a.support());
            assertEquals(AffordanceEvent.Kind.OUTCOME, a.outcome().kind());
            assertFalse(a.outcome().channels().isEmpty());
            assertEquals(List.of("EventCharacteriserModule-RelevantSensorChannelExtractionModule"),
                    a.outcome().characterisers());
            if (a.cue() != null) {
                List<OutcomePrediction> predicted = repo.predictOutcomes(null, Set.of(a.cue().id()));
                assertEquals(a.outcome().id(), predicted.get(0).outcome().id());
            }
        }
        RepositoryStatus repoStatus = repo.getRepositoryStatus();
        assertEquals(database.description(), repoStatus.database());
        assertEquals(1, repoStatus.behaviours());
        assertEquals(2, repoStatus.affordances());
        assertEquals(List.of(), repoStatus.doubtful());
        assertEquals(SchemaMigrations.latest(database.dialect()), repoStatus.schemaVersion());
        ApplicationSpace before = module.getApplicationSpace(DemoData.SPACE);

        // stop every process: some by ENTER, the others by SIGTERM
        for (int i = 0; i < pipeline.size(); i++) {
            if (i % 2 == 0) {
                pipeline.get(i).enter();
            } else {
                pipeline.get(i).terminate();
            }
        }
        for (int i = 0; i < pipeline.size(); i++) {
            int status = pipeline.get(i).waitFor(Duration.ofSeconds(60));
            assertTrue(status == 0 || i % 2 == 1 && status == 143, pipeline.get(i).name() + " ended with " + status
                    + ":\n" + pipeline.get(i).output());
            assertTrue(pipeline.get(i).output().contains("stopped //"), pipeline.get(i).output());
        }
        asm.enter();
        assertEquals(0, asm.waitFor(Duration.ofSeconds(60)), asm.output());
        registry.terminate();
        registry.waitFor(Duration.ofSeconds(30));

        // the repository's database, read by its command (through the module's config) while no module runs
        try (AffordanceDatabase read = AffordanceDatabase.openForReading(database)) {
            assertEquals(Set.of(DemoData.SPACE), read.behaviours());
        }
        ModuleProcesses.Launched list = procs.launch("affordances", macs.ofai.learning.modules.repository.AffordanceQuery
                .class.getName(), "--config", Workspace.config(dir, "AffordanceRepresentationRepository.xml").toString(),
                "list", DemoData.SPACE);
        assertEquals(0, list.waitFor(Duration.ofSeconds(60)), list.output());
        assertEquals(2, list.output().lines().filter(l -> l.contains("/OUTCOME")).count(), list.output());
        // and by a client we did not write, as a planner in another language would
        List<String> triples = ForeignClients.query(database,
                "SELECT coalesce(cue_event, '-'), behaviour, outcome_event, support FROM affordance_triples ORDER BY outcome_event");
        assertEquals(List.of("Action A/GraphPartitioner/0/CUE\tAction A\tAction A/GraphPartitioner/0/OUTCOME\t2",
                "Action A/GraphPartitioner/1/CUE\tAction A\tAction A/GraphPartitioner/1/OUTCOME\t2"), triples,
                "affordance_triples as " + kind + "'s own client reads them");
        if (database.password() != null) {
            for (ModuleProcesses.Launched l : procs.started()) {
                assertFalse(l.output().contains(database.password()), l.name() + " printed the database password");
            }
        }

        // written to ModuleLocationWriter, and read back equal by a restart (which starts its own registry)
        Path written = dir.resolve("var/applicationSpacesModules/learned");
        assertFalse(Files.exists(dir.resolve("var/applicationSpacesModules/learned.open")), "clean stop leaves no marker");
        ApplicationSpace stored = new ApplicationSpacesModuleFileReader().read(written).getApplicationSpace(DemoData.SPACE);
        assertSameContent(before, stored);
        ModuleProcesses.Launched again = procs.startModule(Workspace.config(dir, "ApplicationSpacesModuleLearned.xml"));
        ApplicationSpacesModuleInterface reread = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port
                + "/ApplicationSpacesModule").lookup(ApplicationSpacesModuleInterface.class);
        assertSameContent(before, reread.getApplicationSpace(DemoData.SPACE));
        reread.addTrajectorySet("after restart", DemoData.actionA().getTrajectorySet("ts00"));
        again.terminate(); // SIGTERM: the module is saved as on ENTER
        int status = again.waitFor(Duration.ofSeconds(60));
        assertTrue(status == 0 || status == 143, again.output());
        assertTrue(again.output().contains("stopped //"), again.output());
        var saved = new ApplicationSpacesModuleFileReader().read(written);
        assertEquals(Set.of(DemoData.SPACE, "after restart"), saved.getApplicationSpaceIDs());
        assertSameContent(before, saved.getApplicationSpace(DemoData.SPACE));
    }

    /** Equal TrajectorySets and derived objects of the same names, partitions and channels. */
    static void assertSameContent(ApplicationSpace expected, ApplicationSpace actual) {
        assertNotNull(actual);
        assertEquals(expected.getTrajectorySetIDs(), actual.getTrajectorySetIDs());
        for (TrajectorySet s : expected.getTrajectorySets()) {
            assertEquals(s, actual.getTrajectorySet(s.getID()), s.getID());
        }
        assertEquals(expected.getPartitioners().keySet(), actual.getPartitioners().keySet());
        assertEquals(expected.getChannelExtractors().keySet(), actual.getChannelExtractors().keySet());
        assertEquals(expected.getEventCharacterisers().keySet(), actual.getEventCharacterisers().keySet());
        for (var e : expected.getPartitioners().entrySet()) {
            Partitioner a = actual.getPartitioner(e.getKey());
            assertEquals(e.getValue().getNumberOfPartitions(), a.getNumberOfPartitions());
            for (int k = 0; k < a.getNumberOfPartitions(); k++) {
                assertEquals(e.getValue().getMembers(k), a.getMembers(k));
            }
        }
        for (var e : expected.getChannelExtractors().entrySet()) {
            ChannelExtractor a = actual.getChannelExtractor(e.getKey());
            assertEquals(e.getValue().getType(), a.getType());
            for (int k = 0; k < a.getNumberOfPartitions(); k++) {
                assertEquals(e.getValue().getRelevantChannels(k), a.getRelevantChannels(k));
            }
        }
        assertEquals(expected, actual, "ApplicationSpace.equals");
    }

    interface RemoteCheck {
        boolean get() throws RemoteException;
    }

    static boolean call(RemoteCheck c) {
        try {
            return c.get();
        } catch (RemoteException e) {
            return false;
        }
    }
}
