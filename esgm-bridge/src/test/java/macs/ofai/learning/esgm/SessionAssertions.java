package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.learning.partitioning.GraphPartitioner;

/** Checks of a recorded session against the script that was served. */
final class SessionAssertions {
    private SessionAssertions() {
    }

    /**
     * Every scripted application is one TrajectorySet of the space, with its begin and end of
     * application, and every channel holds exactly the served values stamped within
     * [begin - pre, end + post].
     */
    static void assertRecorded(SimulationScript script, ApplicationSpace space, long pre, long post) throws Exception {
        assertRecorded(script, space, pre, post, Set.of());
    }

    /** As above, where the frames in {@code bad} (by identity of their EntityFrame) must have been skipped. */
    static void assertRecorded(SimulationScript script, ApplicationSpace space, long pre, long post,
            Set<macs.ofai.esgm.EntityFrame> bad) throws Exception {
        DataStructureConverter c = new DataStructureConverter();
        assertNotNull(space, "no ApplicationSpace");
        assertEquals(script.applications().size(), space.size(), "TrajectorySets in " + space);
        for (SimulationScript.Application a : script.applications()) {
            TrajectorySet set = space.getTrajectorySet(ApplicationRecorder.setID(a.begin()));
            assertNotNull(set, "no TrajectorySet for the application at " + a.begin() + " in " + space.getTrajectorySetIDs());
            assertEquals(a.begin(), set.getBeginOfApplication(), set.getID());
            assertEquals(a.end(), set.getEndOfApplication(), set.getID());
            assertEquals(script.streams().size(), set.size(), set.getID() + " " + set.getTrajectoryIDs());
            for (SimulationScript.Stream s : script.streams()) {
                GenericTrajectory<?> t = set.getTrajectory(s.name());
                assertNotNull(t, set.getID() + " has no trajectory '" + s.name() + "'");
                assertEquals(a.begin(), t.getBeginOfApplication());
                assertEquals(a.end(), t.getEndOfApplication());
                List<SimulationScript.Frame> expected = new ArrayList<>();
                for (SimulationScript.Frame f : s.frames()) {
                    if (!bad.contains(f.frame()) && f.stamp() >= a.begin() - pre && f.stamp() <= a.end() + post) {
                        expected.add(f);
                    }
                }
                assertEquals(expected.size(), t.size(), set.getID() + "/" + s.name());
                int preCount = 0;
                int during = 0;
                for (int i = 0; i < expected.size(); i++) {
                    SimulationScript.Frame f = expected.get(i);
                    assertEquals(f.stamp(), t.getTime(i));
                    assertEquals(DataStructureConverter.toStored(c.toValue(f.frame())), t.getData(i),
                            set.getID() + "/" + s.name() + " at " + f.stamp());
                    if (f.stamp() < a.begin()) {
                        preCount++;
                    } else if (f.stamp() <= a.end()) {
                        during++;
                    }
                }
                assertEquals(preCount, t.getPreApplicationTrajectory().size());
                assertEquals(during, t.getApplicationTrajectory().size());
                assertEquals(expected.size() - preCount, t.getPostApplicationTrajectory().size());
                assertTrue(preCount > 0 && during > 0 && expected.size() - preCount - during > 0,
                        "pre, during and post phases all hold data");
            }
        }
    }

    /** Partitioning the space (Part POST) groups the TrajectorySets exactly by scripted outcome. */
    static void assertPartitionsRecoverOutcomes(SimulationScript script, ApplicationSpace space) {
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        StringBuilder why = new StringBuilder("\nclusterers:");
        p.getClusterers().forEach(c -> why.append("\n  ").append(c.getTrajectoryID()).append(" / ")
                .append(c.getComparatorName()).append(": ").append(c.getAssignments()));
        why.append("\nDSGs: ").append(p.getDependencySubGraphs()).append("\noutcomes:");
        script.applications().forEach(a -> why.append(" ").append(ApplicationRecorder.setID(a.begin())).append('=')
                .append(a.outcome()));
        Map<String, Set<Integer>> partitionsByOutcome = new HashMap<>();
        Map<Integer, Set<String>> outcomesByPartition = new HashMap<>();
        for (SimulationScript.Application a : script.applications()) {
            TrajectorySet set = space.getTrajectorySet(ApplicationRecorder.setID(a.begin()));
            int part = p.partitionOf(set);
            assertTrue(part >= 0, set.getID() + " (" + a.outcome() + ") fulfils no partition" + why);
            partitionsByOutcome.computeIfAbsent(a.outcome(), k -> new HashSet<>()).add(part);
            outcomesByPartition.computeIfAbsent(part, k -> new HashSet<>()).add(a.outcome());
        }
        for (var e : partitionsByOutcome.entrySet()) {
            assertEquals(1, e.getValue().size(), "outcome '" + e.getKey() + "' spread over partitions " + e.getValue() + why);
        }
        for (var e : outcomesByPartition.entrySet()) {
            assertEquals(1, e.getValue().size(), "partition " + e.getKey() + " mixes outcomes " + e.getValue() + why);
        }
    }
}
