package macs.ofai.bench.esgm;

import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;

/** The session the ESGM benchmarks serve: 40 lifting applications, 7 streams at 50 Hz. */
final class LiftingBenchSession {
    private LiftingBenchSession() {
    }

    static final int APPLICATIONS = 40;
    /** Frames in the session, as a constant for {@code @OperationsPerInvocation}; checked below. */
    static final int FRAMES = 19_887;
    static final SimulationScript SCRIPT;

    static {
        boolean[] outcomes = new boolean[APPLICATIONS];
        for (int i = 0; i < outcomes.length; i++) {
            outcomes[i] = i % 3 != 1;
        }
        SCRIPT = new LiftingSession().seed(1).script(outcomes);
        int n = 0;
        for (SimulationScript.Stream s : SCRIPT.streams()) {
            n += s.frames().size();
        }
        if (n != FRAMES) {
            throw new IllegalStateException("the session has " + n + " frames, FRAMES says " + FRAMES);
        }
    }
}
