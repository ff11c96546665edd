package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;

class ApplicationRecorderTest {

    private final List<String> warnings = new ArrayList<>();

    private ApplicationRecorder recorder(long pre, long post) {
        return new ApplicationRecorder("state", pre, post, 10_000, 1000, warnings::add);
    }

    private static BehaviourState on(String b) {
        return new BehaviourState(b, true);
    }

    private static BehaviourState off(String b) {
        return new BehaviourState(b, false);
    }

    @Test
    void cutsPreDuringAndPostByStamps() {
        ApplicationRecorder r = recorder(30, 20);
        // state and one channel every 10 ms from 0 to 200; "lift" active 100..140
        List<ApplicationRecorder.Recorded> out = new ArrayList<>();
        for (long t = 0; t <= 200; t += 10) {
            r.addState(t, t >= 100 && t <= 140 ? on("lift") : off("lift"));
            r.add("ir", t, (double) t);
            out.addAll(r.poll(0));
        }
        assertEquals(1, out.size());
        ApplicationRecorder.Recorded rec = out.get(0);
        assertEquals("lift", rec.behaviour());
        TrajectorySet s = rec.set();
        assertEquals(ApplicationRecorder.setID(100), s.getID());
        assertEquals(100, s.getBeginOfApplication());
        assertEquals(140, s.getEndOfApplication());
        GenericTrajectory<?> ir = s.getTrajectory("ir");
        assertEquals(List.of(70L, 80L, 90L, 100L, 110L, 120L, 130L, 140L, 150L, 160L),
                java.util.Arrays.stream(ir.times()).boxed().toList());
        assertEquals(3, ir.getPreApplicationTrajectory().size());
        assertEquals(5, ir.getApplicationTrajectory().size());
        assertEquals(7, ir.getPostApplicationTrajectory().size());
        GenericTrajectory<?> st = s.getTrajectory("state");
        assertEquals(Action.class, st.getType());
        assertEquals(new Action("idle"), st.getData(0));
        assertEquals(new Action("lift"), st.getData(3));
        assertTrue(warnings.isEmpty(), warnings.toString());
    }

    @Test
    void waitsForLaggingChannelsThenRecordsWithWarning() {
        ApplicationRecorder r = recorder(0, 20);
        for (long t = 0; t <= 100; t += 10) {
            r.addState(t, t >= 30 && t <= 50 ? on("push") : off("push"));
            if (t <= 60) {
                r.add("sonar", t, 1.0);
            }
        }
        assertEquals(List.of(), r.poll(1000));
        assertEquals(List.of(), r.poll(1500));
        List<ApplicationRecorder.Recorded> out = r.poll(2000);
        assertEquals(1, out.size());
        assertTrue(warnings.stream().anyMatch(w -> w.contains("[sonar]") && w.contains("'push'")), warnings.toString());
        assertEquals(4, out.get(0).set().getTrajectory("sonar").size()); // 30..60
    }

    @Test
    void pendingApplicationsAreDescribed() {
        ApplicationRecorder r = recorder(0, 100);
        r.addState(0, on("lift"));
        r.addState(10, off("lift"));
        r.addState(20, on("push"));
        assertEquals(List.of(), r.poll(0));
        assertEquals(List.of("'lift' 0..0 (waiting for frames after 100)", "'push' since 20 (still active)"),
                r.describePending());
    }

    @Test
    void switchingBehaviourEndsOneApplicationAndBeginsTheNext() {
        ApplicationRecorder r = recorder(0, 0);
        List<ApplicationRecorder.Recorded> out = new ArrayList<>();
        long t = 0;
        for (BehaviourState s : List.of(off("a"), on("a"), on("a"), on("b"), on("b"), off("b"), off("b"))) {
            r.addState(t, s);
            t += 10;
            out.addAll(r.poll(0));
        }
        assertEquals(List.of("a", "b"), out.stream().map(ApplicationRecorder.Recorded::behaviour).toList());
        assertEquals(10, out.get(0).set().getBeginOfApplication());
        assertEquals(20, out.get(0).set().getEndOfApplication());
        assertEquals(30, out.get(1).set().getBeginOfApplication());
        assertEquals(40, out.get(1).set().getEndOfApplication());
    }

    @Test
    void overlongApplicationIsDroppedWithWarningAndBuffersStayBounded() {
        ApplicationRecorder r = new ApplicationRecorder("state", 10, 10, 100, 0, warnings::add);
        long t = 0;
        for (; t < 5000; t += 10) {
            r.addState(t, t >= 20 ? on("lift") : off("lift"));
            r.add("ir", t, 0.0);
            assertEquals(List.of(), r.poll(0));
        }
        r.addState(t, off("lift"));
        r.add("ir", t, 0.0);
        r.addState(t + 100, off("lift"));
        assertEquals(List.of(), r.poll(0));
        assertEquals(1, warnings.size());
        assertTrue(warnings.get(0).contains("maximum application length"), warnings.get(0));
        assertEquals(0, r.pending());
    }

    @Test
    void liftingScriptGivesOneSetPerApplicationWithTheServedValues() throws Exception {
        boolean[] liftable = {true, false, false, true};
        SimulationScript script = new LiftingSession().seed(5).script(liftable);
        DataStructureConverter c = new DataStructureConverter();
        ApplicationRecorder r = new ApplicationRecorder(LiftingSession.BEHAVIOUR_STATE, 200, 300, 10_000, 1000,
                warnings::add);
        List<ApplicationRecorder.Recorded> out = new ArrayList<>();
        // Interleave the streams tick by tick, as the module's pulls do.
        int n = script.streams().get(0).frames().size();
        for (int i = 0; i < n; i++) {
            for (SimulationScript.Stream s : script.streams()) {
                SimulationScript.Frame f = s.frames().get(i);
                Object v = c.toValue(f.frame());
                if (v instanceof BehaviourState b) {
                    r.addState(f.stamp(), b);
                } else {
                    r.add(s.name(), f.stamp(), v);
                }
            }
            out.addAll(r.poll(0));
        }
        assertEquals(liftable.length, out.size());
        for (int k = 0; k < liftable.length; k++) {
            SimulationScript.Application a = script.applications().get(k);
            TrajectorySet set = out.get(k).set();
            assertEquals(a.begin(), set.getBeginOfApplication());
            assertEquals(a.end(), set.getEndOfApplication());
            assertEquals(script.streams().size(), set.size());
            for (SimulationScript.Stream s : script.streams()) {
                GenericTrajectory<?> t = set.getTrajectory(s.name());
                List<SimulationScript.Frame> expected = s.frames().stream()
                        .filter(f -> f.stamp() >= a.begin() - 200 && f.stamp() <= a.end() + 300).toList();
                assertEquals(expected.size(), t.size(), s.name());
                for (int i = 0; i < expected.size(); i++) {
                    assertEquals(expected.get(i).stamp(), t.getTime(i));
                    assertEquals(DataStructureConverter.toStored(c.toValue(expected.get(i).frame())), t.getData(i));
                }
            }
        }
        assertTrue(warnings.isEmpty(), warnings.toString());
    }
}
