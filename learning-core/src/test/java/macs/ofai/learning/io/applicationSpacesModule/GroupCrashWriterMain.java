package macs.ofai.learning.io.applicationSpacesModule;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.learning.data.TrajectorySet;

/**
 * Run in a separate JVM by {@link GroupCommitTest}, which kills it at a random moment: several
 * threads store TrajectorySets at once through one writer (so that their forces are shared in
 * group commits), each printing {@code stored <set ID>} once its call has returned (the set is
 * then durable).
 */
public final class GroupCrashWriterMain {
    private GroupCrashWriterMain() {
    }

    /** Set {@code i} of thread {@code thread}: a function of both alone, so the reader can check it. */
    static TrajectorySet set(int thread, int i) {
        TrajectorySet s = CrashWriterMain.set(thread * 100_000 + i);
        TrajectorySet named = new TrajectorySet(String.format("t%02d-%05d", thread, i));
        s.getTrajectories().forEach(named::add);
        return named;
    }

    public static void main(String[] args) throws Exception {
        ApplicationSpacesModuleFileWriter w = new ApplicationSpacesModuleFileWriter();
        Path folder = Path.of(args[0]);
        int threads = Integer.parseInt(args[1]);
        List<Thread> all = new ArrayList<>();
        for (int t = 0; t < threads; t++) {
            int thread = t;
            Thread th = new Thread(() -> {
                try {
                    for (int i = 0; ; i++) {
                        TrajectorySet s = set(thread, i);
                        w.writeTrajectorySet(CrashWriterMain.SPACE, s, folder);
                        synchronized (System.out) {
                            System.out.println("stored " + s.getID());
                            System.out.flush();
                        }
                    }
                } catch (Exception e) {
                    e.printStackTrace();
                    System.exit(3);
                }
            });
            th.start();
            all.add(th);
        }
        for (Thread th : all) {
            th.join();
        }
    }
}
