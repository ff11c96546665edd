package macs.ofai.learning.io.applicationSpacesModule;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.internal.FolderLocks;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.internal.Forces;
import macs.ofai.learning.io.internal.ModuleSwap;
import macs.ofai.learning.io.internal.ParallelIO;
import macs.ofai.learning.io.internal.SetFolderWriter;
import macs.ofai.learning.io.internal.SetJournal;
import macs.ofai.learning.io.internal.SpaceLayout;
import macs.ofai.learning.io.internal.StrayFolders;
import macs.ofai.learning.io.internal.SpaceTransaction;
import macs.ofai.learning.io.internal.StoredFile;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Writes an ApplicationSpacesModule into a module folder, one folder per ApplicationSpace (spec
 * 2.3, 3.3.1): mirrored into place, whole and atomically beside ({@link #writeWhole}), per space,
 * or one TrajectorySet at a time. How a failure or a crash leaves the stored module intact is
 * described in the {@linkplain macs.ofai.learning.io.applicationSpacesModule package description}.
 *
 * <p>Thread-safe: in this process, whole-module, per-space writes and removals of one module
 * folder wait for each other and for the single-set writes, which run together and share their
 * forces (group commit). One process at a time may write a module folder.
 */
public final class ApplicationSpacesModuleFileWriter implements ApplicationSpacesModuleWriter {
    /** The marker file a written module folder carries. */
    public static final String MARKER = SpaceLayout.MODULE_MARKER;

    private final SetFolderWriter sets;
    private final boolean durable;

    /** A writer forcing everything to the device before renaming it into place. */
    public ApplicationSpacesModuleFileWriter() {
        this(new GenericTrajectoryXMLFileWriter(), true);
    }

    /**
     * @param trajectories the trajectory writer (e.g. over a custom DataTypeRegistry)
     * @param durable      whether whole-module and per-space writes force files and folders to the
     *                     device (atomicity holds either way); {@link #writeTrajectorySet} always
     *                     forces
     */
    public ApplicationSpacesModuleFileWriter(GenericTrajectoryXMLFileWriter trajectories, boolean durable) {
        this.sets = new SetFolderWriter(Objects.requireNonNull(trajectories));
        this.durable = durable;
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    @Override
    public void write(ApplicationSpacesModule module, String location) throws IOException {
        write(module, Path.of(location));
    }

    /**
     * Mirrors {@code module} into the folder {@code folder}; see the package description.
     *
     * @throws StorageException naming what could not be stored; the stored module is then unchanged
     */
    public void write(ApplicationSpacesModule module, Path folder) throws IOException {
        Objects.requireNonNull(module, "ApplicationSpacesModule");
        List<String> names = spaceFolders(module, folder);
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            ModuleSwap.recover(folder);
            settle(folder);
            if (!Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
                ModuleSwap.replace(folder, ExistingModule.REFUSE, durable, (staging, forces) ->
                        writeInto(module, names, staging, folder, forces));
                return;
            }
            mirror(module, names, folder);
        }
    }

    private void mirror(ApplicationSpacesModule module, List<String> names, Path folder) throws IOException {
        requireModuleFolder(folder);
        List<SpaceTransaction> staged = new ArrayList<>();
        try {
            int i = 0;
            for (ApplicationSpace s : module.getApplicationSpaces()) {
                staged.add(SpaceTransaction.stage(sets, s, folder.resolve(names.get(i++)), durable));
            }
        } catch (IOException | RuntimeException e) {
            staged.forEach(SpaceTransaction::abort);
            throw e;
        }
        for (SpaceTransaction s : staged) {
            s.commit();
        }
        Set<String> keep = new HashSet<>(names);
        for (Path p : SpaceTransaction.list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && !keep.contains(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                Path del = AtomicFiles.temporarySibling(p, "del");
                AtomicFiles.moveAtomically(p, del);
                AtomicFiles.deleteTree(del);
                FolderLocks.forgetPrepared(p);
            } else if (FolderNames.isInternal(name) && name.matches("\\..+\\.(new|del|tmp)-[0-9a-f]{16}")) {
                AtomicFiles.deleteTree(p);
            }
        }
        writeMarker(folder, module.getID());
        if (durable) {
            AtomicFiles.forceFolder(folder);
        }
    }

    /** Writes the whole module into the new folder {@code staging}, naming {@code shown} in errors. */
    private void writeInto(ApplicationSpacesModule module, List<String> names, Path staging, Path shown,
            Forces forces) throws IOException {
        createStaging(staging, shown);
        int i = 0;
        for (ApplicationSpace s : module.getApplicationSpaces()) {
            String name = names.get(i++);
            SpaceTransaction.writeInto(sets, s, staging.resolve(name), shown.resolve(name), forces);
        }
        writeMarkerInto(module, staging, shown, forces);
    }

    private static void createStaging(Path staging, Path shown) throws StorageException {
        try {
            Files.createDirectory(staging);
        } catch (IOException e) {
            throw new StorageException(shown, "cannot create folder " + staging + ": " + AtomicFiles.describe(e), e);
        }
    }

    private static void writeMarkerInto(ApplicationSpacesModule module, Path staging, Path shown, Forces forces)
            throws IOException {
        Path marker = staging.resolve(MARKER);
        AtomicFiles.writeNew(marker, shown.resolve(MARKER), out -> out.write(markerText(module.getID())), false);
        if (forces != null) {
            forces.file(marker);
        }
    }

    /**
     * Writes {@code module} whole at {@code folder}, atomically: built complete beside it under a
     * hidden name, made durable, then renamed into place, so that a reader — also after this
     * process is killed at any moment — finds either what was there before or the new module,
     * whole. Unchanged trajectory files are linked, not copied (see the class description of
     * {@link macs.ofai.learning.io.applicationSpace.ApplicationSpaceFileWriter}). A staging folder
     * left by a killed run of a writer of {@code folder} is removed first.
     *
     * @param ifExists what to do where {@code folder} already holds a module written by this
     *                 program; anything else there (a folder without the marker, a file, a
     *                 symbolic link) is always refused and left as it is
     * @return the dated backup the old module was kept as ({@link ExistingModule#BACKUP}), or null
     * @throws StorageException naming the folder where it may not be replaced, or what could not
     *                          be written; then {@code folder} is as it was
     */
    public Path writeWhole(ApplicationSpacesModule module, Path folder, ExistingModule ifExists) throws IOException {
        Objects.requireNonNull(module, "ApplicationSpacesModule");
        Objects.requireNonNull(ifExists, "ifExists");
        List<String> names = spaceFolders(module, folder);
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            ModuleSwap.recover(folder);
            if (ModuleSwap.isModule(folder)) {
                settle(folder);
            }
            return ModuleSwap.replace(folder, ifExists, durable, (staging, forces) ->
                    writeInto(module, names, staging, folder, forces));
        }
    }

    /**
     * Starts {@link #writeWhole} of {@code module} at {@code folder} and returns at once: its
     * TrajectorySets are written (linked where unchanged) and forced into the hidden staging folder
     * on a thread of its own, while the caller goes on — e.g. partitions the space, to add the
     * partitioner then; {@link WholeWrite#finish} then writes the spaces' derived objects
     * (partitioners, channel extractors, event characterisers) and the marker as they are at that
     * moment and puts the module in place, as {@code writeWhole} does. Until then the module's
     * TrajectorySets must not change (finish refuses when they did), and {@code folder} is held by
     * this writer as {@code writeWhole} holds it; a process killed meanwhile leaves only the staging
     * folder, which the next write of {@code folder} removes.
     *
     * @throws StorageException naming the folder where it may not be replaced under {@code ifExists},
     *                          or the ID that has no folder name; nothing is then started
     */
    public WholeWrite beginWhole(ApplicationSpacesModule module, Path folder, ExistingModule ifExists)
            throws IOException {
        Objects.requireNonNull(module, "ApplicationSpacesModule");
        Objects.requireNonNull(ifExists, "ifExists");
        List<String> names = spaceFolders(module, folder);
        List<ApplicationSpace> spaces = List.copyOf(module.getApplicationSpaces());
        List<List<TrajectorySet>> sets = new ArrayList<>();
        List<Map<String, String>> setNames = new ArrayList<>();
        for (int i = 0; i < spaces.size(); i++) {
            sets.add(spaces.get(i).getTrajectorySetList());
            setNames.add(SpaceTransaction.setNames(spaces.get(i), folder.resolve(names.get(i))));
        }
        FolderLocks.Held held = FolderLocks.exclusive(folder);
        try {
            ModuleSwap.recover(folder);
            if (ModuleSwap.isModule(folder)) {
                settle(folder);
            }
            ModuleSwap.check(folder, ifExists);
        } catch (IOException | RuntimeException e) {
            held.close();
            throw e;
        }
        return new WholeWrite(module, folder, ifExists, names, spaces, sets, setNames, held);
    }

    /**
     * A whole-module write begun by {@link #beginWhole}: its sets are being staged. Exactly one of
     * {@link #finish} and {@link #close} ends it; {@code close} after {@code finish} does nothing,
     * so that it may stand in a try-with-resources. Both are called by the thread that began it,
     * which holds the folder's lock meanwhile.
     */
    public final class WholeWrite implements AutoCloseable {
        private final ApplicationSpacesModule module;
        private final Path folder;
        private final List<String> names;
        private final List<ApplicationSpace> spaces;
        private final List<List<TrajectorySet>> sets;
        private final FolderLocks.Held held;
        private final AtomicBoolean cancelled = new AtomicBoolean();
        private final CompletableFuture<ModuleSwap.Staged> staged = new CompletableFuture<>();
        private final Thread stager;
        private boolean ended;

        private WholeWrite(ApplicationSpacesModule module, Path folder, ExistingModule ifExists, List<String> names,
                List<ApplicationSpace> spaces, List<List<TrajectorySet>> sets, List<Map<String, String>> setNames,
                FolderLocks.Held held) {
            this.module = module;
            this.folder = folder;
            this.names = names;
            this.spaces = spaces;
            this.sets = sets;
            this.held = held;
            stager = new Thread(() -> {
                try {
                    staged.complete(ModuleSwap.stage(folder, ifExists, durable, (staging, forces) -> {
                        createStaging(staging, folder);
                        for (int i = 0; i < spaces.size(); i++) {
                            String name = names.get(i);
                            SpaceTransaction.writeSetsInto(ApplicationSpacesModuleFileWriter.this.sets, sets.get(i),
                                    setNames.get(i), staging.resolve(name), folder.resolve(name), forces, cancelled::get);
                        }
                        if (cancelled.get()) {
                            throw new CancellationException("the write of " + folder + " was closed");
                        }
                    }));
                } catch (Throwable t) {
                    staged.completeExceptionally(t);
                }
            }, "macs-stage " + folder.getFileName());
            stager.setDaemon(true);
            stager.start();
        }

        /**
         * Waits for the sets to be staged, writes the spaces' derived objects and the marker, forces
         * them and puts the module in place; see {@link #writeWhole}.
         *
         * @return the dated backup the old module was kept as ({@link ExistingModule#BACKUP}), or null
         * @throws StorageException naming what could not be written; then {@code folder} is as it was
         * @throws IllegalStateException if the module's TrajectorySets changed since
         *                               {@link #beginWhole} (then {@code folder} is as it was), or
         *                               it was finished or closed before
         */
        public Path finish() throws IOException {
            if (ended) {
                throw new IllegalStateException("the write of " + folder + " was finished or closed before");
            }
            ended = true;
            try (FolderLocks.Held h = held) {
                ModuleSwap.Staged s = awaitStaged();
                try (s) {
                    List<ApplicationSpace> now = List.copyOf(module.getApplicationSpaces());
                    boolean same = now.size() == spaces.size();
                    for (int i = 0; same && i < now.size(); i++) {
                        same = now.get(i) == spaces.get(i) && sameSets(now.get(i).getTrajectorySetList(), sets.get(i));
                    }
                    if (!same) {
                        throw new IllegalStateException("the ApplicationSpaces or TrajectorySets of module '"
                                + module.getID() + "' changed while it was being written to " + folder
                                + "; nothing was written there");
                    }
                    return s.finish((staging, forces) -> {
                        for (int i = 0; i < spaces.size(); i++) {
                            String name = names.get(i);
                            SpaceTransaction.writeObjectsInto(spaces.get(i), staging.resolve(name), folder.resolve(name), forces);
                        }
                        writeMarkerInto(module, staging, folder, forces);
                    });
                }
            }
        }

        /** Stops the staging where it was not finished, removes it, and lets go of the folder. */
        @Override
        public void close() throws IOException {
            if (ended) {
                return;
            }
            ended = true;
            cancelled.set(true);
            try (FolderLocks.Held h = held) {
                try {
                    awaitStaged().close();
                } catch (IOException | RuntimeException e) {
                    // the staging failed or was cancelled: it removed itself
                }
            }
        }

        private ModuleSwap.Staged awaitStaged() throws IOException {
            boolean interrupted = false;
            try {
                while (true) {
                    try {
                        return staged.get();
                    } catch (InterruptedException e) {
                        interrupted = true;
                    } catch (ExecutionException e) {
                        ParallelIO.rethrow(e.getCause());
                    }
                }
            } finally {
                if (interrupted) {
                    Thread.currentThread().interrupt();
                }
            }
        }
    }

    private static boolean sameSets(List<TrajectorySet> a, List<TrajectorySet> b) {
        if (a.size() != b.size()) {
            return false;
        }
        for (int i = 0; i < a.size(); i++) {
            if (a.get(i) != b.get(i)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Refuses, with the exception {@link #writeWhole} would throw, a {@code folder} that may not
     * be replaced under {@code ifExists}; changes nothing (a check before long work).
     *
     * @throws StorageException naming {@code folder} where it may not be replaced
     */
    public void checkWhole(Path folder, ExistingModule ifExists) throws StorageException {
        ModuleSwap.check(folder, Objects.requireNonNull(ifExists, "ifExists"));
    }

    @Override
    public void writeApplicationSpace(ApplicationSpace space, String location) throws IOException {
        writeApplicationSpace(space, Path.of(location));
    }

    /**
     * Mirrors one ApplicationSpace into the module folder {@code folder} (created where missing).
     *
     * @throws StorageException naming what could not be stored; the stored space is then unchanged
     */
    public void writeApplicationSpace(ApplicationSpace space, Path folder) throws IOException {
        String name = spaceFolder(space.getID(), folder);
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            settle(folder);
            prepareModuleFolder(folder);
            SpaceTransaction tx = SpaceTransaction.stage(sets, space, folder.resolve(name), durable);
            try {
                tx.commit();
            } catch (IOException | RuntimeException e) {
                tx.abort();
                throw e;
            }
        }
    }

    @Override
    public void writeTrajectorySet(String spaceID, TrajectorySet set, String location) throws IOException {
        writeTrajectorySet(spaceID, set, Path.of(location));
    }

    /**
     * Stores one TrajectorySet into space {@code spaceID} of the module folder {@code folder}
     * (both created where missing), durable on return; see the package description. Concurrent
     * calls share their forces.
     *
     * @throws StorageException naming what could not be stored; then nothing was changed
     */
    public void writeTrajectorySet(String spaceID, TrajectorySet set, Path folder) throws IOException {
        Objects.requireNonNull(set, "TrajectorySet");
        String name = spaceFolder(spaceID, folder);
        Path space = folder.resolve(name);
        String enc = SpaceTransaction.setFolderName(set.getID(), space);
        Path target = space.resolve(enc);
        SpaceTransaction.checkTrajectoryNames(set, target);
        List<SetJournal.TrajectoryFile> files = sets.encode(set, target);
        try (FolderLocks.Held held = FolderLocks.shared(folder)) {
            prepareForSets(folder);
            prepareModuleFolder(folder);
            SpaceTransaction.createDurably(space);
            FolderLocks.prepareOnce(space, () -> SpaceTransaction.recover(space));
            SetJournal journal = SetJournal.of(folder);
            SetJournal.Receipt receipt = journal.append(new SetJournal.Entry(name, enc, files));
            // durable now; the layout follows, forced at the journal's checkpoint
            Forces forces = new Forces();
            boolean published = false;
            try {
                publish(files, target, forces);
                published = true;
            } catch (IOException | RuntimeException e) {
                // refused: the record goes too, so that neither a reader nor a recovery brings it back
                try {
                    journal.revoke(receipt);
                } catch (IOException r) {
                    e.addSuppressed(r);
                }
                throw e;
            } finally {
                journal.applied(receipt, published ? forces : null);
            }
        }
    }

    /** Writes a set's files into a hidden folder and renames it to {@code target}, not forcing. */
    private static void publish(List<SetJournal.TrajectoryFile> files, Path target, Forces forces) throws IOException {
        Path tmp = AtomicFiles.temporarySibling(target, "new");
        Forces staged = new Forces();
        try {
            SetFolderWriter.write(files, tmp, target, staged);
        } catch (IOException | RuntimeException e) {
            AtomicFiles.deleteQuietly(tmp);
            throw e;
        }
        Path aside = AtomicFiles.moveInto(tmp, target);
        // what was written under the hidden name is forced later under its final one
        for (Forces.Target t : staged.drain()) {
            Path p = target.resolve(tmp.relativize(t.path()).toString());
            if (t.file()) {
                forces.file(p);
            } else {
                forces.folder(p);
            }
        }
        forces.folder(target.toAbsolutePath().getParent());
        if (aside != null) {
            try {
                AtomicFiles.deleteTree(aside);
            } catch (IOException e) {
                // the set is in place; what it replaced stays under its hidden name, which readers
                // pass over while the set's folder exists, and the next whole write removes
                System.getLogger(ApplicationSpacesModuleFileWriter.class.getName()).log(System.Logger.Level.WARNING,
                        "could not delete " + aside + " (what " + target + " replaced): " + e.getMessage());
            }
        }
    }

    /**
     * The first single-set write of this process to {@code folder}: puts back a module a killed
     * swap left aside, and replays the journals a killed writer left.
     */
    private static void prepareForSets(Path folder) throws IOException {
        FolderLocks.prepareOnce(folder, () -> {
            ModuleSwap.recover(folder);
            replayJournal(folder);
            StrayFolders.quarantine(folder);
        });
    }

    /** Replays the journals a killed writer of {@code folder} left into its layout, durably. */
    private static void replayJournal(Path folder) throws IOException {
        SetJournal.recover(folder, (entry, forces) -> {
            Path space = folder.resolve(entry.spaceFolder());
            SpaceTransaction.createDurably(space);
            SpaceTransaction.recover(space);
            publish(entry.files(), space.resolve(entry.setFolder()), forces);
        });
    }

    /**
     * Before a whole-folder write (the caller holds the folder exclusively): replays a killed
     * writer's journals, and makes what this process journaled durable in the layout, so that no
     * journal is left to override what the write puts in place.
     */
    private static void settle(Path folder) throws IOException {
        if (!Files.isDirectory(folder, LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        prepareForSets(folder);
        SetJournal.of(folder).checkpointAll();
    }

    @Override
    public boolean removeTrajectorySet(String spaceID, String setID, String location) throws IOException {
        Path folder = Path.of(location);
        Path space = folder.resolve(spaceFolder(spaceID, folder));
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            settle(folder);
            if (!Files.isDirectory(space, LinkOption.NOFOLLOW_LINKS)) {
                return false;
            }
            return SpaceTransaction.removeSet(setID, space);
        }
    }

    /**
     * Whether {@code location} holds stored data: anything but a missing folder, an empty one, or
     * an empty module (only the marker and the writers' hidden working names) — nothing that a
     * write there could lose.
     *
     * @throws StorageException naming the folder where it cannot be listed
     */
    @Override
    public boolean holdsData(String location) throws IOException {
        Path folder = Path.of(location);
        if (StoredFile.attributes(folder) == null) {
            // absent, unless a writer was killed while swapping a module in: then it is aside
            return !ModuleSwap.readable(folder).equals(folder);
        }
        if (!Files.isDirectory(folder, LinkOption.NOFOLLOW_LINKS)) {
            return true;
        }
        for (Path p : SpaceTransaction.list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name)) {
                return true;
            }
        }
        return false;
    }

    /**
     * Renames what is stored at {@code location} to the dated backup
     * {@code <location>.backup-<yyyyMMdd-HHmmss>} beside it (nothing is copied or deleted), durably.
     *
     * @return the backup's location
     * @throws StorageException naming the folder where it cannot be renamed
     */
    @Override
    public String keepAsBackup(String location) throws IOException {
        Path folder = Path.of(location);
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            ModuleSwap.recover(folder);
            settle(folder);
            Path backup = ModuleSwap.keepAsBackup(folder);
            return backup.toString();
        }
    }

    private void prepareModuleFolder(Path folder) throws IOException {
        if (ModuleSwap.isModule(folder)) {
            return; // marked: what every add after the first finds, with one look
        }
        if (Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
            requireModuleFolder(folder);
        } else {
            SpaceTransaction.createDurably(folder);
        }
        if (!Files.exists(folder.resolve(MARKER), LinkOption.NOFOLLOW_LINKS)) {
            Path n = folder.toAbsolutePath().normalize().getFileName();
            writeMarker(folder, n == null ? "module" : n.toString());
        }
    }

    /**
     * Refuses to mirror into a folder that is neither marked nor made of folders only (and a
     * symbolic link to anything but a marked folder).
     */
    private static void requireModuleFolder(Path folder) throws StorageException {
        if (!Files.isDirectory(folder)) {
            throw new StorageException(folder, "is not a folder; cannot store an ApplicationSpacesModule there");
        }
        if (ModuleSwap.isModule(folder)) {
            return;
        }
        if (Files.isSymbolicLink(folder)) {
            throw new StorageException(folder, "is a symbolic link to a folder that carries no " + MARKER
                    + " marker: refusing to write (and thereby delete) through it");
        }
        for (Path p : SpaceTransaction.list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && !Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                throw new StorageException(folder, "holds the file '" + name + "' and no " + MARKER
                        + " marker: it does not look like an ApplicationSpacesModule folder, refusing to write"
                        + " (and thereby delete) into it");
            }
        }
    }

    private static byte[] markerText(String moduleID) {
        return ("ApplicationSpacesModule " + moduleID + "\n").getBytes(StandardCharsets.UTF_8);
    }

    private static void writeMarker(Path folder, String moduleID) throws IOException {
        byte[] text = markerText(moduleID);
        AtomicFiles.write(folder.resolve(MARKER), out -> out.write(text));
    }

    private static List<String> spaceFolders(ApplicationSpacesModule module, Path folder) throws StorageException {
        List<String> names = new ArrayList<>();
        for (ApplicationSpace s : module.getApplicationSpaces()) {
            names.add(spaceFolder(s.getID(), folder));
        }
        return names;
    }

    private static String spaceFolder(String spaceID, Path folder) throws StorageException {
        try {
            return SpaceLayout.spaceFolder(Objects.requireNonNull(spaceID, "ApplicationSpace ID"));
        } catch (IllegalArgumentException e) {
            throw new StorageException(folder, "ApplicationSpace: " + e.getMessage(), e);
        }
    }
}
