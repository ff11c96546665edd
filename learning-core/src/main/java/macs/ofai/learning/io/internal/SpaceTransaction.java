package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.BooleanSupplier;
import java.util.regex.Pattern;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.StoredObjectFormat;
import macs.ofai.learning.io.channelExtractor.ChannelExtractorStorage;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.partitioner.PartitionerStorage;

/**
 * One mirroring write of an ApplicationSpace folder as a transaction (the crash-safety protocol of
 * the {@linkplain macs.ofai.learning.io.applicationSpace package description}):
 * {@link #stage} writes the new content beside the old under hidden names and makes it durable,
 * {@link #commit} renames it into place and removes what the space no longer holds,
 * {@link #abort} removes what was staged; {@link #recover} completes or undoes what a killed
 * writer left. Afterwards the folder holds exactly the space's sets and derived objects.
 *
 * <p>Into a folder that does not exist the whole space is staged in a hidden sibling and renamed
 * in at commit. Into an existing folder, each new or changed set is staged beside its place (a
 * set already stored as it would be written is left alone, see
 * {@link SetFolderWriter#unchanged}) and each object file beside its own.
 *
 * <p>Not thread-safe; the caller holds the folder's lock ({@link FolderLocks}) from stage to
 * commit or abort.
 */
public final class SpaceTransaction {
    /** The hidden working names of the writers: {@code .<name>.<kind>-<16 hex digits>}. */
    static final Pattern WORKING = Pattern.compile("\\..+\\.(new|old|del|tmp)-[0-9a-f]{16}");

    private final Path folder;
    private final boolean durable;
    /** The hidden sibling the whole space was staged in, where the folder did not exist; else null. */
    private final Path freshStage;
    /** Staged set folders by final name (existing folder only). */
    private final Map<String, Path> sets = Collections.synchronizedMap(new HashMap<>());
    /** Set folders already stored as they would be written: left as they are. */
    private final Set<String> kept = ConcurrentHashMap.newKeySet();
    /** Staged object files by kind folder and final file name. */
    private final Map<String, Map<String, Path>> objects = new HashMap<>();
    private final List<Path> createdKindFolders = new ArrayList<>();
    private boolean finished;

    private SpaceTransaction(Path folder, boolean durable, Path freshStage) {
        this.folder = folder;
        this.durable = durable;
        this.freshStage = freshStage;
    }

    /**
     * Stages the mirror of {@code space} into {@code folder}: everything new is written beside the
     * stored content under hidden names and, where {@code durable}, forced to the device. On
     * failure everything staged is removed and the exception thrown; the stored data is untouched.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored
     */
    public static SpaceTransaction stage(SetFolderWriter writer, ApplicationSpace space, Path folder, boolean durable)
            throws IOException {
        Map<String, String> names = setNames(space, folder);
        if (!Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
            Path parent = folder.toAbsolutePath().getParent();
            createDurably(parent);
            Path tmp = AtomicFiles.temporarySibling(folder, "new");
            SpaceTransaction tx = new SpaceTransaction(folder, durable, tmp);
            try {
                Forces forces = durable ? new Forces() : null;
                writeInto(writer, space, names, tmp, folder, forces);
                if (forces != null) {
                    forces.forceAll();
                }
            } catch (IOException | RuntimeException e) {
                AtomicFiles.deleteQuietly(tmp);
                throw e;
            }
            return tx;
        }
        if (!Files.isDirectory(folder, LinkOption.NOFOLLOW_LINKS)) {
            throw new StorageException(folder, "is not a folder; cannot store an ApplicationSpace there");
        }
        recover(folder);
        SpaceTransaction tx = new SpaceTransaction(folder, durable, null);
        try {
            tx.stageExisting(writer, space, names);
        } catch (IOException | RuntimeException e) {
            tx.abort();
            throw e;
        }
        return tx;
    }

    private void stageExisting(SetFolderWriter writer, ApplicationSpace space, Map<String, String> names)
            throws IOException {
        Forces forces = durable ? new Forces() : null;
        ParallelIO.map(space.getTrajectorySetList(), set -> {
            String enc = names.get(set.getID());
            Path existing = folder.resolve(enc);
            if (Files.isDirectory(existing, LinkOption.NOFOLLOW_LINKS) && writer.unchanged(set, existing)) {
                kept.add(enc);
                return null;
            }
            Path tmp = AtomicFiles.temporarySibling(existing, "new");
            sets.put(enc, tmp);
            writer.write(set, tmp, existing, forces);
            return null;
        }, ParallelIO.writeThreads());
        for (Kind<?> k : kinds(space)) {
            Path dir = folder.resolve(k.folder);
            Map<String, Path> staged = new HashMap<>();
            objects.put(k.folder, staged);
            if (k.objects.isEmpty()) {
                continue;
            }
            if (!Files.isDirectory(dir, LinkOption.NOFOLLOW_LINKS)) {
                if (Files.exists(dir, LinkOption.NOFOLLOW_LINKS)) {
                    throw new StorageException(dir, "is not a folder; cannot store " + k.folder + " there");
                }
                SetFolderWriter.createFolder(dir, dir);
                createdKindFolders.add(dir);
            }
            for (Map.Entry<String, ?> e : k.objects.entrySet()) {
                String file = SpaceLayout.objectFile(e.getKey());
                Path target = dir.resolve(file);
                Path tmp = AtomicFiles.writeTemporary(target, out -> k.write(e.getValue(), out, target.toString()), false);
                staged.put(file, tmp);
                if (forces != null) {
                    forces.file(tmp);
                }
            }
        }
        if (forces != null) {
            forces.forceAll();
        }
    }

    /**
     * Renames the staged sets and files into place and removes what the space no longer holds;
     * where durable, the renames are forced to the device.
     *
     * @throws StorageException if a rename fails (rare: the staged content is complete, and the
     *                          old version of a set stays readable)
     */
    public void commit() throws IOException {
        requireOpen();
        finished = true;
        if (freshStage != null) {
            AtomicFiles.moveAtomically(freshStage, folder);
            if (durable) {
                AtomicFiles.forceFolder(folder.toAbsolutePath().getParent());
            }
            return;
        }
        // Renames first (quick, and each leaves a readable state), deletions after, in parallel.
        List<Path> garbage = new ArrayList<>();
        synchronized (sets) {
            for (Map.Entry<String, Path> e : sets.entrySet()) {
                Path aside = AtomicFiles.moveInto(e.getValue(), folder.resolve(e.getKey()));
                if (aside != null) {
                    garbage.add(aside);
                }
            }
        }
        for (Path p : list(folder)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && !SpaceLayout.isReserved(name) && !sets.containsKey(name)
                    && !kept.contains(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                Path del = AtomicFiles.temporarySibling(p, "del");
                AtomicFiles.moveAtomically(p, del);
                garbage.add(del);
            }
        }
        for (Map.Entry<String, Map<String, Path>> k : objects.entrySet()) {
            Path dir = folder.resolve(k.getKey());
            for (Map.Entry<String, Path> f : k.getValue().entrySet()) {
                AtomicFiles.commit(f.getValue(), dir.resolve(f.getKey()), false);
            }
            if (Files.isDirectory(dir, LinkOption.NOFOLLOW_LINKS)) {
                for (Path p : list(dir)) {
                    String name = p.getFileName().toString();
                    if (SpaceLayout.objectName(name) != null && !k.getValue().containsKey(name)
                            && Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                        delete(p);
                    }
                }
                if (k.getValue().isEmpty() && list(dir).isEmpty()) {
                    delete(dir);
                } else if (durable) {
                    AtomicFiles.forceFolder(dir);
                }
            }
        }
        if (durable) {
            AtomicFiles.forceFolder(folder);
        }
        ParallelIO.map(garbage, p -> {
            AtomicFiles.deleteTree(p);
            return null;
        }, ParallelIO.writeThreads());
    }

    /** Removes the staged content; what was stored before is untouched. */
    public void abort() {
        if (finished) {
            return;
        }
        finished = true;
        if (freshStage != null) {
            AtomicFiles.deleteQuietly(freshStage);
            return;
        }
        synchronized (sets) {
            sets.values().forEach(AtomicFiles::deleteQuietly);
        }
        objects.values().forEach(m -> m.values().forEach(AtomicFiles::deleteQuietly));
        createdKindFolders.forEach(AtomicFiles::deleteQuietly);
    }

    private void requireOpen() {
        if (finished) {
            throw new IllegalStateException("the transaction on " + folder + " was already committed or aborted");
        }
    }

    /**
     * Writes {@code space} complete into the new folder {@code folder} (no renaming: the caller
     * makes it visible, as the module writer does with a whole module); errors name files under
     * {@code shown}, the folder's final place. New files and folders go into {@code forces}
     * (null: nothing is forced).
     *
     * @throws StorageException naming the ID, file or folder that could not be stored
     */
    public static void writeInto(SetFolderWriter writer, ApplicationSpace space, Path folder, Path shown,
            Forces forces) throws IOException {
        writeInto(writer, space, setNames(space, shown), folder, shown, forces);
    }

    private static void writeInto(SetFolderWriter writer, ApplicationSpace space, Map<String, String> names,
            Path folder, Path shown, Forces forces) throws IOException {
        writeSetsInto(writer, space.getTrajectorySetList(), names, folder, shown, forces, null);
        writeObjectsInto(space, folder, shown, forces);
    }

    /**
     * The first part of {@link #writeInto(SetFolderWriter, ApplicationSpace, Path, Path, Forces)}:
     * creates the new space folder {@code folder} and writes {@code sets} into it, their folder
     * names taken from {@code names} (from {@link #setNames}).
     *
     * @param stop null, or asked before each set: where it says true, the writing ends with a
     *             {@link CancellationException}
     */
    public static void writeSetsInto(SetFolderWriter writer, List<TrajectorySet> sets, Map<String, String> names,
            Path folder, Path shown, Forces forces, BooleanSupplier stop) throws IOException {
        SetFolderWriter.createFolder(folder, shown);
        ParallelIO.map(sets, set -> {
            if (stop != null && stop.getAsBoolean()) {
                throw new CancellationException("the write of " + shown + " was stopped");
            }
            String enc = names.get(set.getID());
            writer.write(set, folder.resolve(enc), shown.resolve(enc), forces);
            return null;
        }, ParallelIO.writeThreads());
        if (forces != null) {
            forces.folder(folder);
        }
    }

    /**
     * The second part: writes the derived objects of {@code space} (partitioners, channel
     * extractors, event characterisers) into its space folder {@code folder}, which exists.
     *
     * @throws StorageException naming the object that has no file name, or what could not be written
     */
    public static void writeObjectsInto(ApplicationSpace space, Path folder, Path shown, Forces forces)
            throws IOException {
        checkObjectNames(space, shown);
        boolean added = false;
        for (Kind<?> k : kinds(space)) {
            if (k.objects.isEmpty()) {
                continue;
            }
            added = true;
            Path dir = folder.resolve(k.folder);
            SetFolderWriter.createFolder(dir, shown.resolve(k.folder));
            for (Map.Entry<String, ?> e : k.objects.entrySet()) {
                Path file = dir.resolve(SpaceLayout.objectFile(e.getKey()));
                Path shownFile = shown.resolve(k.folder).resolve(file.getFileName().toString());
                AtomicFiles.writeNew(file, shownFile, out -> k.write(e.getValue(), out, shownFile.toString()), false);
                if (forces != null) {
                    forces.file(file);
                }
            }
            if (forces != null) {
                forces.folder(dir);
            }
        }
        if (forces != null && added) {
            forces.folder(folder);
        }
    }

    /**
     * Stores one TrajectorySet into the space folder {@code spaceFolder} (created where missing),
     * replacing a stored set of the same ID, and returns once it is durable in place: written
     * complete into a hidden folder, then made durable and renamed in by {@code commits} together
     * with the sets other threads store meanwhile. The caller holds the lock of the space folder
     * or of the module folder around it, shared.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored; then what
     *                          was stored is untouched
     */
    public static void storeSet(SetFolderWriter writer, GroupCommit commits, TrajectorySet set, Path spaceFolder)
            throws IOException {
        String enc = setFolderName(set.getID(), spaceFolder);
        Path target = spaceFolder.resolve(enc);
        checkTrajectoryNames(set, target);
        createDurably(spaceFolder);
        FolderLocks.prepareOnce(spaceFolder, () -> recover(spaceFolder));
        Path tmp = AtomicFiles.temporarySibling(target, "new");
        Forces forces = new Forces();
        try {
            writer.write(set, tmp, target, forces);
        } catch (IOException | RuntimeException e) {
            AtomicFiles.deleteQuietly(tmp);
            throw e;
        }
        commits.publish(tmp, target, forces);
    }

    /**
     * Removes the stored TrajectorySet {@code setID} from {@code spaceFolder}, durably: renamed to
     * a hidden name in one step, the folder forced, then deleted. The caller holds the folder's
     * lock exclusively.
     *
     * @return whether it was stored
     * @throws StorageException naming the folder that could not be removed
     */
    public static boolean removeSet(String setID, Path spaceFolder) throws IOException {
        Path target = spaceFolder.resolve(setFolderName(setID, spaceFolder));
        if (!Files.isDirectory(target, LinkOption.NOFOLLOW_LINKS)) {
            return false;
        }
        Path del = AtomicFiles.temporarySibling(target, "del");
        AtomicFiles.moveAtomically(target, del);
        AtomicFiles.forceFolder(spaceFolder);
        AtomicFiles.deleteTree(del);
        return true;
    }

    /**
     * Completes or undoes what a killed writer left in {@code spaceFolder}: a set renamed aside
     * whose replacement never arrived is put back; staged, removed and temporary leftovers are
     * deleted. The caller is the folder's only writer (it holds the folder's lock, and no other
     * process writes the folder).
     *
     * @throws StorageException naming what could not be put back or deleted
     */
    public static void recover(Path spaceFolder) throws IOException {
        if (!Files.isDirectory(spaceFolder, LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        for (Path p : list(spaceFolder)) {
            String name = p.getFileName().toString();
            if (!WORKING.matcher(name).matches()) {
                if (SpaceLayout.isReserved(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                    for (Path q : list(p)) {
                        if (WORKING.matcher(q.getFileName().toString()).matches()) {
                            AtomicFiles.deleteTree(q);
                        }
                    }
                }
                continue;
            }
            String target = SpaceLayout.asideTarget(name);
            if (target != null && !Files.exists(spaceFolder.resolve(target), LinkOption.NOFOLLOW_LINKS)) {
                AtomicFiles.moveAtomically(p, spaceFolder.resolve(target));
            } else {
                AtomicFiles.deleteTree(p);
            }
        }
    }

    /**
     * Creates {@code dir} and missing parents, forcing each parent that got a new entry. Safe
     * against other threads and processes creating the same folders at the same time: a folder
     * that another caller makes between this one's look and its create is accepted, and its
     * parent forced here too.
     *
     * @throws StorageException where a part of the path is not a folder or cannot be created
     */
    public static void createDurably(Path dir) throws IOException {
        Path abs = dir.toAbsolutePath();
        try {
            if (Files.readAttributes(abs, BasicFileAttributes.class).isDirectory()) {
                return;
            }
            throw new StorageException(abs, "is not a folder");
        } catch (NoSuchFileException e) {
            // missing (or a link that leads nowhere): created below
        } catch (StorageException e) {
            throw e;
        } catch (IOException e) {
            throw new StorageException(abs, "cannot examine: " + AtomicFiles.describe(e), e);
        }
        createDurably(abs.getParent());
        try {
            Files.createDirectory(abs);
        } catch (FileAlreadyExistsException e) {
            // made by another caller since the look above, or a link that leads nowhere
            if (!Files.isDirectory(abs)) {
                throw new StorageException(abs, "is not a folder", e);
            }
        } catch (IOException e) {
            throw new StorageException(abs, "cannot create folder: " + AtomicFiles.describe(e), e);
        }
        AtomicFiles.forceFolder(abs.getParent());
    }

    /**
     * Returns the entries of {@code dir}, sorted.
     *
     * @throws StorageException naming the folder where it is missing or cannot be listed
     */
    public static List<Path> list(Path dir) throws StorageException {
        List<Path> out = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir)) {
            for (Path p : ds) {
                out.add(p);
            }
        } catch (NoSuchFileException e) {
            throw new StorageException(dir, "folder does not exist", e);
        } catch (IOException e) {
            throw new StorageException(dir, "cannot list folder: " + AtomicFiles.describe(e), e);
        }
        out.sort(null);
        return out;
    }

    private static void delete(Path p) throws StorageException {
        try {
            Files.delete(p);
        } catch (IOException e) {
            throw new StorageException(p, "cannot delete: " + AtomicFiles.describe(e), e);
        }
    }

    // ------------------------------------------------------------------ names

    /**
     * Returns the folder names of the space's sets by set ID, after checking that every set,
     * trajectory and object has a name and no two sets share one — before anything is written.
     *
     * @throws StorageException naming {@code folder} and the ID at fault
     */
    public static Map<String, String> setNames(ApplicationSpace space, Path folder) throws StorageException {
        Map<String, String> sets = new HashMap<>();
        Set<String> used = new HashSet<>();
        for (TrajectorySet s : space.getTrajectorySets()) {
            String enc = setFolderName(s.getID(), folder);
            if (!used.add(enc)) {
                throw new StorageException(folder, "two TrajectorySets have the folder name '" + enc + "'");
            }
            sets.put(s.getID(), enc);
            checkTrajectoryNames(s, folder.resolve(enc));
        }
        checkObjectNames(space, folder);
        return sets;
    }

    /**
     * Checks that every derived object of {@code space} has a file name.
     *
     * @throws StorageException naming the object's folder under {@code folder} and its name
     */
    private static void checkObjectNames(ApplicationSpace space, Path folder) throws StorageException {
        for (Kind<?> k : kinds(space)) {
            for (String name : k.objects.keySet()) {
                try {
                    SpaceLayout.objectFile(name);
                } catch (IllegalArgumentException e) {
                    throw new StorageException(folder.resolve(k.folder), "cannot store '" + name + "': " + e.getMessage(), e);
                }
            }
        }
    }

    /**
     * Returns the folder name of the set {@code setID} in {@code spaceFolder}.
     *
     * @throws StorageException naming the folder where the ID has no folder name
     */
    public static String setFolderName(String setID, Path spaceFolder) throws StorageException {
        try {
            return SpaceLayout.setFolder(setID);
        } catch (IllegalArgumentException e) {
            throw new StorageException(spaceFolder, "TrajectorySet: " + e.getMessage(), e);
        }
    }

    /**
     * Checks that every trajectory of {@code s} has a folder name.
     *
     * @throws StorageException naming {@code setFolder} and the ID at fault
     */
    public static void checkTrajectoryNames(TrajectorySet s, Path setFolder) throws StorageException {
        for (String id : s.getTrajectoryIDs()) {
            try {
                SpaceLayout.trajectoryFolder(id);
            } catch (IllegalArgumentException e) {
                throw new StorageException(setFolder, "trajectory: " + e.getMessage(), e);
            }
        }
    }

    // ------------------------------------------------------------------ derived objects

    /** One family of derived objects of a space, with its format. */
    private record Kind<T>(String folder, StoredObjectFormat<T, ?, ?> format, Map<String, T> objects) {
        @SuppressWarnings("unchecked")
        void write(Object o, OutputStream out, String fileName) throws IOException {
            format.write((T) o, out, fileName);
        }
    }

    private static List<Kind<?>> kinds(ApplicationSpace space) {
        return List.of(
                new Kind<>(SpaceLayout.PARTITIONERS, PartitionerStorage.FORMAT, space.getPartitioners()),
                new Kind<>(SpaceLayout.CHANNEL_EXTRACTORS, ChannelExtractorStorage.FORMAT, space.getChannelExtractors()),
                new Kind<>(SpaceLayout.EVENT_CHARACTERISERS, EventCharacteriserStorage.FORMAT,
                        space.getEventCharacterisers()));
    }
}
