package macs.ofai.learning.modules.learningcontrol;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.it.ModuleProcesses;
import macs.ofai.learning.modules.it.PostgresServer;
import macs.ofai.learning.modules.it.TestDatabase;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.repository.Affordance;
import macs.ofai.learning.modules.repository.AffordanceRepresentationRepository;
import macs.ofai.learning.modules.repository.DatabaseLocation;
import macs.ofai.learning.modules.repository.LearningRun;
import macs.ofai.learning.modules.repository.RepositoryStatus;
import macs.ofai.learning.modules.repository.TrackRecord;
import macs.ofai.learning.modules.repository.UsageReport;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/**
 * The feedback loop of spec 5.1.5 over real RMI in one JVM, on SQLite and on PostgreSQL: the
 * demo is learned and pushed; a scripted planner uses its affordances. Reports that agree change
 * nothing (no doubt, no re-partitioning below the Threshold, the same learning). Reports that
 * contradict DSG 1 mark it doubtful; the PartitioningControlModule re-partitions the space with
 * the newer TrajectorySet although the Threshold is not reached, DataSupplyControl pushes the new
 * learning, and it replaces the doubtful one.
 */
class FeedbackLoopTest {

    private static final String B = DemoData.SPACE;
    private static final String O0 = B + "/GraphPartitioner/0/OUTCOME";
    private static final String O1 = B + "/GraphPartitioner/1/OUTCOME";

    @TempDir
    Path dir;

    private Registry registry;
    private final List<Remote> exported = new java.util.ArrayList<>();
    private PartitioningControlModuleCounterBased control;
    private DataSupplyControl supply;
    private AffordanceRepresentationRepository repository;

    @AfterEach
    void stop() throws Exception {
        if (control != null) {
            control.close();
        }
        if (supply != null) {
            supply.close();
        }
        for (Remote r : exported) {
            UnicastRemoteObject.unexportObject(r, true);
        }
        if (repository != null) {
            repository.close();
        }
        if (registry != null) {
            UnicastRemoteObject.unexportObject(registry, true);
        }
    }

    private void bind(String id, Remote r) throws Exception {
        registry.rebind(id, RmiEndpoints.export(r, "127.0.0.1"));
        exported.add(r);
    }

    /** {@code from} under another ID: a later trial that looked the same. */
    private static TrajectorySet copy(TrajectorySet from, String id) {
        TrajectorySet s = new TrajectorySet(id);
        for (GenericTrajectory<?> t : from.getTrajectories()) {
            s.add(t);
        }
        s.setBeginOfApplication(from.getBeginOfApplication());
        s.setEndOfApplication(from.getEndOfApplication());
        return s;
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void contradictingReportsRepartitionTheSpaceAndAgreeingOnesChangeNothing(TestDatabase kind) throws Exception {
        int port = ModuleProcesses.freePort();
        String at = "//127.0.0.1:" + port + "/";
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        ApplicationSpacesModule asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "x"),
                "ApplicationSpacesModule"));
        PartitioningModule pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", "macs.ofai.learning.partitioning.GraphPartitioner"), "GraphPartitioner"));
        Map<String, String> repo = new HashMap<>(Map.of("DoubtfulFailureRate", "0.5", "DoubtfulMinimumUses", "6"));
        DatabaseLocation l = kind.location(dir, "feedback");
        if (kind == TestDatabase.SQLITE) {
            repo.put("RepositoryLocation", l.sqliteFile().getParent().toString());
        } else {
            repo.put("JdbcURL", l.jdbcURL());
            repo.put("JdbcUser", l.user());
            repo.put("JdbcPasswordFile", PostgresServer.shared().passwordFile(dir).toString());
        }
        repository = new AffordanceRepresentationRepository(ParameterProvider.of(repo, "AffordanceRepresentationRepository"));
        bind("ApplicationSpacesModule", asm);
        bind("GraphPartitioner", pm);
        bind("AffordanceRepresentationRepository", repository);
        // intervals far longer than the test: only checkNow() checks
        control = new PartitioningControlModuleCounterBased(ParameterProvider.of(Map.of("Threshold", "4",
                "UpdateInterval", "3600", "ApplicationSpacesModuleInterface", at + "ApplicationSpacesModule",
                "PartitioningModuleInterface", at + "GraphPartitioner",
                "AffordanceRepresentationRepositoryInterface", at + "AffordanceRepresentationRepository"),
                "PartitioningControlModule"));
        supply = new DataSupplyControl(ParameterProvider.of(Map.of("UpdateInterval", "3600",
                "ApplicationSpacesModuleInterface", at + "ApplicationSpacesModule",
                "AffordanceRepresentationRepositoryInterface", at + "AffordanceRepresentationRepository"),
                "DataSupplyControlModule"));
        ApplicationSpacesModuleInterface space = RmiEndpoints.ModuleURL.parse(at + "ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
        AffordanceRepresentationRepositoryInterface planner = RmiEndpoints.ModuleURL.parse(
                at + "AffordanceRepresentationRepository").lookup(AffordanceRepresentationRepositoryInterface.class);

        // learn the demo: two DSGs, pushed as run 1
        List<TrajectorySet> demo = DemoData.actionA().getTrajectorySetList();
        for (TrajectorySet s : demo) {
            space.addTrajectorySet(B, s);
        }
        assertEquals(Set.of(B), control.checkNow());
        assertEquals(Set.of(B), supply.checkNow());
        long run1 = planner.getHistory(B).get(0).runID();
        assertEquals(Set.of(O0, O1), Set.copyOf(planner.getAffordances(B).stream().map(a -> a.outcome().id()).toList()));

        // the planner applies the behaviour where DSG 0 holds; a trial is recorded; the outcome is as predicted
        space.addTrajectorySet(B, copy(demo.get(0), "trial-1"));
        long revision = planner.getRevision();
        for (int i = 0; i < 8; i++) {
            TrackRecord t = planner.reportUsage(new UsageReport(B, null, O0, O0, "scripted planner", i));
            assertFalse(t.doubtful());
        }
        assertEquals(List.of(), planner.getDoubtfulDsgs());
        assertEquals(Set.of(), control.checkNow(), "one new set, below the Threshold, no doubt: no partitioning");
        assertEquals(Set.of(), supply.checkNow());
        assertEquals(revision, planner.getRevision(), "agreeing reports change no affordance");
        assertEquals(1, planner.getHistory(B).size());
        assertEquals(1, control.getNumberOfPartitionings(B));

        // where DSG 1 was predicted, DSG 0's outcome follows, more often than not
        space.addTrajectorySet(B, copy(demo.get(1), "trial-2"));
        boolean doubtful = false;
        for (int i = 0; i < 6; i++) {
            doubtful = planner.reportUsage(new UsageReport(B, null, O1, i % 3 == 0 ? O1 : O0, "scripted planner", i))
                    .doubtful();
        }
        assertTrue(doubtful, "4 of 6 failed, more than 0.5 of at least 6 uses");
        RepositoryStatus st = planner.getRepositoryStatus();
        assertEquals(1, st.doubtful().size());
        assertEquals(1, st.doubtful().get(0).dsg());
        assertEquals(run1, st.doubtful().get(0).runID());
        assertEquals(revision + 1, st.revision());

        // the control module re-partitions the space at once with the newer sets, and the new learning replaces it
        assertEquals(Set.of(B), control.checkNow(), "re-partitioned below the Threshold: " + control.getLastError());
        assertEquals(1, control.getNumberOfRelearnings(B));
        assertEquals(2, control.getNumberOfPartitionings(B));
        assertEquals(Set.of(B), supply.checkNow());
        assertEquals(List.of(), planner.getDoubtfulDsgs(), "the doubtful learning is no longer current");
        List<LearningRun> h = planner.getHistory(B);
        assertEquals(2, h.size());
        assertEquals(List.of(1), h.get(0).doubtfulDsgs());
        assertEquals(h.get(1).runID(), h.get(0).replacedBy());
        assertTrue(h.get(1).current());
        assertEquals(6, h.get(1).trajectorySets(), "learned with the newer sets");
        assertTrue(planner.getBehaviourAffordances(B).trajectorySetIDs().containsAll(Set.of("trial-1", "trial-2")));
        for (TrackRecord t : planner.getTrackRecords(B)) {
            assertEquals(0, t.uses(), "a fresh track record: " + t);
        }
        List<Affordance> now = planner.getAffordances(B);
        assertFalse(now.isEmpty());
        assertTrue(now.stream().anyMatch(a -> a.outcome().support() == 4), "DSG 0 now counts the two trials: " + now);

        // and from now on agreeing reports change nothing again
        long after = planner.getRevision();
        for (int i = 0; i < 8; i++) {
            planner.reportUsage(new UsageReport(B, null, now.get(0).outcome().id(), now.get(0).outcome().id(),
                    "scripted planner", i));
        }
        assertEquals(Set.of(), control.checkNow());
        assertEquals(Set.of(), supply.checkNow());
        assertEquals(after, planner.getRevision());
        assertNull(control.getLastError());
    }
}
