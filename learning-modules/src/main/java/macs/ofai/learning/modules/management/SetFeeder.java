package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeMap;

import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileReader;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.NotStoredException;

/**
 * The RMI client that feeds a running ApplicationSpacesModule ({@code bin/architecture add}, the
 * spec's "RMI client"): reads TrajectorySets from a folder — one TrajectorySet per sub-folder (an
 * ApplicationSpace folder), a single TrajectorySet folder, or a whole stored
 * ApplicationSpacesModule (its space of the given ID, or its only space) — and adds each to an
 * ApplicationSpace, skipping those already there, so that a run cut short and started again
 * completes the job and adds no set twice. A set that does not read is reported (file and line)
 * and the others are added; a set the module refuses is reported likewise.
 */
final class SetFeeder {

    private static final String TRAJECTORY_FILE = "trajectory.xml";

    /** What a run did. */
    record Result(int added, int skipped, int failed) {
    }

    /** The connection to the module was lost: the run stops; the next completes it. */
    static final class LostConnection extends Exception {
        private static final long serialVersionUID = 1L;

        LostConnection(String message, Throwable cause) {
            super(message, cause);
        }
    }

    private final ApplicationSpacesModuleInterface module;
    private final String target;
    private final PrintStream out;
    private final PrintStream err;
    private final boolean terminal;

    /**
     * A feeder of {@code module} (named {@code target} in messages); progress to {@code out} as a
     * bar where {@code terminal}, as lines otherwise; problems to {@code err}.
     */
    SetFeeder(ApplicationSpacesModuleInterface module, String target, PrintStream out, PrintStream err,
            boolean terminal) {
        this.module = module;
        this.target = target;
        this.out = out;
        this.err = err;
        this.terminal = terminal;
    }

    /**
     * The TrajectorySet folders {@code folder} holds for space {@code spaceID}, by set folder name.
     *
     * @throws IOException          if the folder cannot be listed
     * @throws IllegalArgumentException if it holds no TrajectorySet, or a module with several
     *                              spaces none of which is {@code spaceID}
     */
    static List<Path> setFolders(Path folder, String spaceID) throws IOException {
        if (!Files.isDirectory(folder)) {
            throw new IllegalArgumentException(folder + ": " + (Files.exists(folder) ? "is not a folder" : "does not exist"));
        }
        List<Path> sets = setFoldersIn(folder, spaceID);
        Path root = folder.toRealPath();
        for (Path set : sets) {
            requireInside(root, folder, set);
        }
        return sets;
    }

    /**
     * Refuses a set folder that is, or holds, a symbolic link leading out of the fed folder
     * {@code root} (its real path): {@code add} reads what the user named, nothing else — a link
     * to another folder, or a {@code trajectory.xml} linked to {@code /etc/shadow}, is named and
     * nothing is added. Links that stay inside the fed folder are followed.
     */
    private static void requireInside(Path root, Path folder, Path set) throws IOException {
        List<Path> look = new ArrayList<>();
        look.add(set);
        for (Path c : children(set)) {
            look.add(c);
            look.add(c.resolve(TRAJECTORY_FILE));
        }
        for (Path p : look) {
            if (!Files.exists(p, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                continue;
            }
            Path real = p.toRealPath();
            if (!real.startsWith(root)) {
                throw new IllegalArgumentException(p + " leads out of " + folder + " (to " + real + ", through a symbolic"
                        + " link): add reads only what the folder holds; nothing was added (copy the file in, or feed"
                        + " the folder it is in)");
            }
        }
    }

    private static List<Path> setFoldersIn(Path folder, String spaceID) throws IOException {
        if (isSet(folder)) {
            return List.of(folder);
        }
        List<Path> sets = children(folder).stream().filter(SetFeeder::isSetQuietly).toList();
        if (!sets.isEmpty()) {
            return sets;
        }
        TreeMap<String, Path> spaces = new TreeMap<>();
        for (Path c : children(folder)) {
            if (children(c).stream().anyMatch(SetFeeder::isSetQuietly)) {
                spaces.put(ApplicationSpaceFileReader.idOfFolder(c), c);
            }
        }
        Path space = spaces.get(spaceID);
        if (space == null && spaces.size() == 1) {
            space = spaces.firstEntry().getValue();
        }
        if (space == null) {
            throw new IllegalArgumentException(folder + ": " + (spaces.isEmpty() ? "holds no TrajectorySet (a set folder "
                    + "holds one folder per trajectory, each with its " + TRAJECTORY_FILE + ")"
                    : "a module with the ApplicationSpaces " + spaces.keySet() + ", none of them '" + spaceID + "'"));
        }
        return children(space).stream().filter(SetFeeder::isSetQuietly).toList();
    }

    private static boolean isSet(Path folder) throws IOException {
        for (Path c : children(folder)) {
            if (Files.isRegularFile(c.resolve(TRAJECTORY_FILE))) {
                return true;
            }
        }
        return false;
    }

    private static boolean isSetQuietly(Path folder) {
        try {
            return isSet(folder);
        } catch (IOException e) {
            return false;
        }
    }

    /** The visible sub-folders, by name. */
    private static List<Path> children(Path folder) throws IOException {
        List<Path> out = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(folder)) {
            for (Path p : ds) {
                if (Files.isDirectory(p) && !p.getFileName().toString().startsWith(".")) {
                    out.add(p);
                }
            }
        }
        out.sort(null);
        return out;
    }

    /**
     * Adds the sets of {@code folders} to space {@code spaceID}.
     *
     * @throws LostConnection where the module stopped answering (the sets acknowledged before stay)
     */
    /** The counts of the add in progress (read by another thread: an interrupted add reports them). */
    private volatile int added;
    private volatile int skipped;
    private volatile int failed;

    private volatile boolean stopRequested;
    private final java.util.concurrent.CountDownLatch left = new java.util.concurrent.CountDownLatch(1);

    /** What the add in progress (or the last one) has done so far. */
    Result soFar() {
        return new Result(added, skipped, failed);
    }

    /**
     * Asks the add in progress to stop after the set it is adding (from another thread: SIGTERM
     * or Ctrl-C), waits up to {@code millis} for it, and returns what it has done.
     */
    Result stop(long millis) {
        stopRequested = true;
        try {
            left.await(millis, java.util.concurrent.TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return soFar();
    }

    Result add(String spaceID, List<Path> folders) throws LostConnection {
        Set<String> present;
        try {
            present = new HashSet<>(module.getTrajectorySetIDs(spaceID));
        } catch (RemoteException e) {
            throw new LostConnection(target + " does not answer: " + e.getMessage(), e);
        }
        ApplicationSpaceFileReader reader = new ApplicationSpaceFileReader();
        added = 0;
        skipped = 0;
        failed = 0;
        int done = 0;
        try {
            for (Path f : folders) {
                if (stopRequested) {
                    break;
                }
                String id;
                try {
                    id = ApplicationSpaceFileReader.idOfFolder(f);
                } catch (StorageException e) {
                    err.println(problem(e.getMessage()));
                    failed++;
                    continue;
                }
                if (present.contains(id)) {
                    skipped++;
                } else {
                    try {
                        TrajectorySet set = reader.readTrajectorySet(f, id);
                        module.addTrajectorySet(spaceID, set);
                        added++;
                        present.add(id);
                        if (!terminal) {
                            out.println("added TrajectorySet " + id + " (" + (done + 1) + "/" + folders.size() + ")");
                        }
                    } catch (StorageException e) {
                        err.println(problem(e.getMessage()));
                        failed++;
                    } catch (IllegalArgumentException e) {
                        err.println(problem(f + ": " + target + " refused TrajectorySet '" + id + "': " + e.getMessage()));
                        failed++;
                    } catch (RemoteException e) {
                        Throwable c = e.getCause();
                        if (c instanceof IllegalArgumentException || NotStoredException.in(e) != null) {
                            err.println(problem(f + ": " + target + " refused TrajectorySet '" + id + "': " + e.getMessage()));
                            failed++;
                        } else {
                            progress(done, folders.size(), added, skipped, failed);
                            throw new LostConnection(target + " stopped answering at TrajectorySet '" + id + "' ("
                                    + added + " added before): " + e.getMessage(), e);
                        }
                    }
                }
                done++;
                progress(done, folders.size(), added, skipped, failed);
            }
        } finally {
            left.countDown();
        }
        if (terminal) {
            out.println();
        }
        return new Result(added, skipped, failed);
    }

    private String problem(String message) {
        return (terminal ? "\r\033[K" : "") + message;
    }

    private void progress(int done, int total, int added, int skipped, int failed) {
        if (!terminal) {
            return;
        }
        int width = 30;
        int filled = total == 0 ? width : done * width / total;
        out.print("\r[" + "#".repeat(filled) + ".".repeat(width - filled) + "] " + done + "/" + total + " sets: "
                + added + " added, " + skipped + " already there, " + failed + " failed");
        out.flush();
    }
}
