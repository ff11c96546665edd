package macs.ofai.learning.io.applicationSpacesModule;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.IoTestData;

/**
 * Run in a separate JVM by {@link CrashSafetyTest}, which kills it at a random moment: stores
 * TrajectorySets one by one through the incremental API, and replaces one set again and again,
 * printing {@code stored <set ID>} once each call has returned (the set is then durable).
 */
public final class CrashWriterMain {
    static final String SPACE = "crash space";
    static final String REPLACED = "replaced";

    private CrashWriterMain() {
    }

    /** The content of set {@code i}: a function of i alone, so the reader can check it. */
    static TrajectorySet set(int i) {
        List<GenericTrajectory<?>> ts = new ArrayList<>();
        for (int k = 0; k < 4; k++) {
            ts.add(IoTestData.doubles("channel " + k, 1000L * i, 2000, 10L * i + k));
        }
        return IoTestData.set(String.format("set %04d", i), ts, 1000L * i + 50, 1000L * i + 500);
    }

    /** Version {@code v} of the set that is replaced repeatedly. */
    static TrajectorySet replaced(int v) {
        return IoTestData.set(REPLACED, List.of(IoTestData.doubles("c", 0, 1000 + v, v),
                IoTestData.doubles("d", 0, 500 + v, v + 1)), null, null);
    }

    public static void main(String[] args) throws Exception {
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        Path folder = Path.of(args[0]);
        for (int i = 0; ; i++) {
            w.writeTrajectorySet(SPACE, set(i), folder);
            System.out.println("stored " + set(i).getID());
            w.writeTrajectorySet(SPACE, replaced(i), folder);
            System.out.println("replaced " + i);
            System.out.flush();
        }
    }
}
