package macs.ofai.learning.io.applicationSpace;

import macs.ofai.learning.io.internal.SpaceLayout;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.locks.ReentrantLock;
import java.util.regex.Pattern;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.internal.FolderNames;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.internal.ParallelIO;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.StoredObjectFormat;
import macs.ofai.learning.io.channelExtractor.ChannelExtractorStorage;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.partitioner.PartitionerStorage;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Writes an ApplicationSpace into a folder (spec 2.3): a folder per TrajectorySet holding a folder
 * per GenericTrajectory with its {@code trajectory.xml}, and the derived objects as
 * {@code partitioners/<name>.xml}, {@code channelExtractors/<name>.xml},
 * {@code eventCharacterisers/<name>.xml}. The layout, the names and the crash-safety protocol are
 * described in the {@linkplain macs.ofai.learning.io.applicationSpace package description}.
 *
 * <p>{@link #write(ApplicationSpace, Path)} mirrors the space: afterwards the folder holds exactly
 * its sets and objects. It is two-phase: {@link #stage} writes every new set folder and object
 * file beside the old ones (hidden names) and, on any failure, removes them and throws with the
 * stored data untouched; {@link Staged#commit()} then renames them into place. A set whose stored
 * files already are, byte for byte, what would be written is left as it is, so rewriting a large,
 * mostly unchanged space costs reading, not writing and forcing.
 * {@link #writeTrajectorySet} stores one set as it arrives and returns only once it is durable.
 *
 * <p>Every ID is checked to have a folder name before anything is written, and every trajectory to
 * read back ({@link GenericTrajectoryXMLFileWriter#check}). Sets are written by several threads.
 * Mutating calls of all instances in this process are serialised (one writer at a time per
 * process; a second process must not write the same folder).
 */
public final class ApplicationSpaceFileWriter implements ApplicationSpaceWriter {
    /** Serialises mutations (see the class description). */
    private static final ReentrantLock LOCK = new ReentrantLock();
    /** Space folders already recovered by {@link #writeTrajectorySet} in this process. */
    private static final Set<Path> RECOVERED = ConcurrentHashMap.newKeySet();
    private static final Pattern WORKING = Pattern.compile("\\..+\\.(new|old|del|tmp)-[0-9a-f]{16}");

    private final GenericTrajectoryXMLFileWriter trajectories;
    private final boolean durable;

    /** A writer that forces every file and folder to the device before renaming it into place. */
    public ApplicationSpaceFileWriter() {
        this(new GenericTrajectoryXMLFileWriter(), true);
    }

    /**
     * @param trajectories the trajectory writer (e.g. one over a custom DataTypeRegistry)
     * @param durable      whether {@link #write} forces files and folders to the device before
     *                     renaming them in (atomicity holds either way; durability across a power
     *                     loss needs it). {@link #writeTrajectorySet} always forces.
     */
    public ApplicationSpaceFileWriter(GenericTrajectoryXMLFileWriter trajectories, boolean durable) {
        this.trajectories = Objects.requireNonNull(trajectories, "trajectories");
        this.durable = durable;
    }

    /**
     * The lock that serialises the mutations of storage folders in this process; a caller of
     * {@link #stage} holds it from staging to commit or abort (the module writer does).
     */
    public static ReentrantLock storageLock() {
        return LOCK;
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    /** Mirrors {@code space} into the folder {@code location}; see {@link #write(ApplicationSpace, Path)}. */
    @Override
    public void write(ApplicationSpace space, String location) throws IOException {
        write(space, Path.of(location));
    }

    /**
     * Mirrors {@code space} into {@code folder} (created where missing): afterwards it holds
     * exactly the space's sets and derived objects. On failure what was stored is untouched.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored
     */
    public void write(ApplicationSpace space, Path folder) throws IOException {
        LOCK.lock();
        try {
            stage(space, folder).commit();
        } finally {
            LOCK.unlock();
        }
    }

    /** Staged content of a {@link #stage} call: commit it, or abort it. */
    public interface Staged {
        /**
         * Renames the staged sets and files into place and removes what the space no longer holds.
         *
         * @throws IOException if a rename fails (rare: the staged content is complete, and the
         *                     old version of a set stays readable, see the package description)
         */
        void commit() throws IOException;

        /** Removes the staged content; what was stored before is untouched. */
        void abort();
    }

    /**
     * Phase one of {@link #write(ApplicationSpace, Path)}: writes the new content of {@code folder}
     * beside the old one, under hidden names. On failure everything staged is removed and the
     * exception thrown; the stored data is untouched. The caller holds {@link #storageLock()} until
     * it has committed or aborted.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored
     */
    public Staged stage(ApplicationSpace space, Path folder) throws IOException {
        Names names = names(space, folder);
        if (!Files.exists(folder, LinkOption.NOFOLLOW_LINKS)) {
            Path parent = folder.toAbsolutePath().getParent();
            createDurably(parent);
            Path tmp = AtomicFiles.temporarySibling(folder, "new");
            try {
                writeInto(space, names, tmp, folder, durable);
            } catch (IOException | RuntimeException e) {
                deleteQuietly(tmp);
                throw e;
            }
            return new Staged() {
                @Override
                public void commit() throws IOException {
                    AtomicFiles.moveAtomically(tmp, folder);
                    if (durable) {
                        AtomicFiles.forceFolder(parent);
                    }
                }

                @Override
                public void abort() {
                    deleteQuietly(tmp);
                }
            };
        }
        if (!Files.isDirectory(folder, LinkOption.NOFOLLOW_LINKS)) {
            throw new StorageException(folder, "is not a folder; cannot store an ApplicationSpace there");
        }
        recover(folder);
        ExistingStage st = new ExistingStage(folder);
        try {
            List<TrajectorySet> sets = space.getTrajectorySetList();
            ParallelIO.map(sets, set -> {
                String enc = names.sets.get(set.getID());
                Path existing = folder.resolve(enc);
                if (Files.isDirectory(existing, LinkOption.NOFOLLOW_LINKS) && unchanged(set, existing)) {
                    st.kept.add(enc);
                    return null;
                }
                Path tmp = AtomicFiles.temporarySibling(existing, "new");
                st.sets.put(enc, tmp);
                writeSet(set, tmp, existing, durable);
                return null;
            }, ParallelIO.writeThreads());
            for (Kind<?> k : kinds(space)) {
                Path dir = folder.resolve(k.folder);
                Map<String, Path> staged = new HashMap<>();
                st.objects.put(k.folder, staged);
                if (k.objects.isEmpty()) {
                    continue;
                }
                if (!Files.isDirectory(dir)) {
                    if (Files.exists(dir, LinkOption.NOFOLLOW_LINKS)) {
                        throw new StorageException(dir, "is not a folder; cannot store " + k.folder + " there");
                    }
                    Files.createDirectory(dir);
                    st.createdKindFolders.add(dir);
                }
                for (Map.Entry<String, ?> e : k.objects.entrySet()) {
                    String file = SpaceLayout.objectFile(e.getKey());
                    Path target = dir.resolve(file);
                    staged.put(file, AtomicFiles.writeTemporary(target,
                            out -> k.write(e.getValue(), out, target.toString()), durable));
                }
            }
        } catch (IOException | RuntimeException e) {
            st.abort();
            throw e;
        }
        return st;
    }

    /** The staged state of an existing folder. */
    private final class ExistingStage implements Staged {
        final Path folder;
        final Map<String, Path> sets = Collections.synchronizedMap(new HashMap<>());
        /** Set folders whose stored files already are what would be written: left as they are. */
        final Set<String> kept = ConcurrentHashMap.newKeySet();
        final Map<String, Map<String, Path>> objects = new HashMap<>();
        final List<Path> createdKindFolders = new ArrayList<>();

        ExistingStage(Path folder) {
            this.folder = folder;
        }

        @Override
        public void commit() throws IOException {
            // Renames first (quick, and each leaves a readable state), deletions after, in parallel.
            List<Path> garbage = new ArrayList<>();
            for (Map.Entry<String, Path> e : sets.entrySet()) {
                Path target = folder.resolve(e.getKey());
                if (Files.exists(target, LinkOption.NOFOLLOW_LINKS)) {
                    Path aside = AtomicFiles.temporarySibling(target, "old");
                    AtomicFiles.moveAtomically(target, aside);
                    garbage.add(aside);
                }
                AtomicFiles.moveAtomically(e.getValue(), target);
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
                            Files.delete(p);
                        }
                    }
                    if (k.getValue().isEmpty() && list(dir).isEmpty()) {
                        Files.delete(dir);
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

        @Override
        public void abort() {
            synchronized (sets) {
                sets.values().forEach(ApplicationSpaceFileWriter::deleteQuietly);
            }
            objects.values().forEach(m -> m.values().forEach(ApplicationSpaceFileWriter::deleteQuietly));
            for (Path d : createdKindFolders) {
                deleteQuietly(d);
            }
        }
    }

    /**
     * Writes {@code space} completely into {@code folder}, which must not exist yet (no renaming:
     * the caller makes the folder visible, as the module writer does with a whole new module).
     *
     * @param shown the folder's final place, named in errors
     * @param force whether to force every file and folder to the device
     */
    public void writeInto(ApplicationSpace space, Path folder, Path shown, boolean force) throws IOException {
        writeInto(space, names(space, shown), folder, shown, force);
    }

    private void writeInto(ApplicationSpace space, Names names, Path folder, Path shown, boolean force)
            throws IOException {
        createFolder(folder);
        ParallelIO.map(space.getTrajectorySetList(), set -> {
            String enc = names.sets.get(set.getID());
            writeSet(set, folder.resolve(enc), shown.resolve(enc), force);
            return null;
        }, ParallelIO.writeThreads());
        for (Kind<?> k : kinds(space)) {
            if (k.objects.isEmpty()) {
                continue;
            }
            Path dir = folder.resolve(k.folder);
            createFolder(dir);
            for (Map.Entry<String, ?> e : k.objects.entrySet()) {
                Path file = dir.resolve(SpaceLayout.objectFile(e.getKey()));
                String shownFile = shown.resolve(k.folder).resolve(file.getFileName().toString()).toString();
                writeNewFile(file, out -> k.write(e.getValue(), out, shownFile), force);
            }
            if (force) {
                AtomicFiles.forceFolder(dir);
            }
        }
        if (force) {
            AtomicFiles.forceFolder(folder);
        }
    }

    /**
     * Stores one TrajectorySet into the ApplicationSpace folder {@code spaceFolder} (created where
     * missing), replacing a stored set of the same ID, and returns once it is durable: the set is
     * written complete into a hidden folder, forced to the device, renamed into place atomically,
     * and the space folder forced. A crash at any moment leaves the set absent, or its previous
     * version, or the new one — each complete. Other sets and derived objects are not touched.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored; then what
     *                          was stored is untouched
     */
    public void writeTrajectorySet(TrajectorySet set, Path spaceFolder) throws IOException {
        Objects.requireNonNull(set, "TrajectorySet");
        String enc = setFolderName(set.getID(), spaceFolder);
        checkTrajectoryNames(set, spaceFolder.resolve(enc));
        LOCK.lock();
        try {
            createDurably(spaceFolder);
            if (RECOVERED.add(spaceFolder.toAbsolutePath().normalize())) {
                recover(spaceFolder);
            }
            Path target = spaceFolder.resolve(enc);
            Path tmp = AtomicFiles.temporarySibling(target, "new");
            try {
                writeSet(set, tmp, target, true);
            } catch (IOException | RuntimeException e) {
                deleteQuietly(tmp);
                throw e;
            }
            publish(tmp, target);
            AtomicFiles.forceFolder(spaceFolder);
        } finally {
            LOCK.unlock();
        }
    }

    /**
     * Removes the stored TrajectorySet {@code setID} from {@code spaceFolder}, durably; the folder
     * disappears in one step (renamed to a hidden name, then deleted).
     *
     * @return whether it was stored
     */
    public boolean removeTrajectorySet(String setID, Path spaceFolder) throws IOException {
        Path target = spaceFolder.resolve(setFolderName(setID, spaceFolder));
        LOCK.lock();
        try {
            if (!Files.isDirectory(target, LinkOption.NOFOLLOW_LINKS)) {
                return false;
            }
            removeFolder(target);
            AtomicFiles.forceFolder(spaceFolder);
            return true;
        } finally {
            LOCK.unlock();
        }
    }

    /**
     * Completes or undoes what a crashed writer left in {@code spaceFolder}: a set renamed aside
     * whose replacement never arrived is put back; staged, removed and temporary leftovers are
     * deleted.
     */
    public static void recover(Path spaceFolder) throws IOException {
        if (!Files.isDirectory(spaceFolder)) {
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

    // ------------------------------------------------------------------ sets and files

    /** Renames the complete folder {@code tmp} to {@code target}, replacing (via an aside name) a stored one. */
    private static void publish(Path tmp, Path target) throws IOException {
        if (Files.exists(target, LinkOption.NOFOLLOW_LINKS)) {
            Path aside = AtomicFiles.temporarySibling(target, "old");
            AtomicFiles.moveAtomically(target, aside);
            AtomicFiles.moveAtomically(tmp, target);
            AtomicFiles.deleteTree(aside);
        } else {
            AtomicFiles.moveAtomically(tmp, target);
        }
    }

    /** Removes a folder so that no half of it is ever visible. */
    private static void removeFolder(Path p) throws IOException {
        Path del = AtomicFiles.temporarySibling(p, "del");
        AtomicFiles.moveAtomically(p, del);
        AtomicFiles.deleteTree(del);
    }

    /**
     * Writes {@code set} into the new folder {@code dir}; errors name the files under
     * {@code shownDir}, the set's final place.
     */
    private void writeSet(TrajectorySet set, Path dir, Path shownDir, boolean force) throws IOException {
        createFolder(dir);
        for (GenericTrajectory<?> t : set.getTrajectories()) {
            String name = SpaceLayout.trajectoryFolder(t.getID());
            Path td = dir.resolve(name);
            createFolder(td);
            Path file = td.resolve(SpaceLayout.TRAJECTORY_FILE);
            String shown = shownDir.resolve(name).resolve(SpaceLayout.TRAJECTORY_FILE).toString();
            trajectories.check(t, shown);
            writeNewFile(file, out -> trajectories.write(t, out, shown), force);
            if (force) {
                AtomicFiles.forceFolder(td);
            }
        }
        if (force) {
            AtomicFiles.forceFolder(dir);
        }
    }

    /**
     * Whether the folder {@code dir} already stores exactly {@code set}: the same trajectory
     * folders, each file byte for byte what would be written now. Then a mirroring write leaves it.
     */
    private boolean unchanged(TrajectorySet set, Path dir) throws IOException {
        Set<String> expected = new HashSet<>();
        for (String id : set.getTrajectoryIDs()) {
            expected.add(SpaceLayout.trajectoryFolder(id));
        }
        Set<String> present = new HashSet<>();
        for (Path p : list(dir)) {
            String name = p.getFileName().toString();
            if (!FolderNames.isInternal(name) && Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                present.add(name);
            }
        }
        if (!present.equals(expected)) {
            return false;
        }
        for (GenericTrajectory<?> t : set.getTrajectories()) {
            Path file = dir.resolve(SpaceLayout.trajectoryFolder(t.getID())).resolve(SpaceLayout.TRAJECTORY_FILE);
            if (!Files.isRegularFile(file, LinkOption.NOFOLLOW_LINKS)) {
                return false;
            }
            byte[] old = Files.readAllBytes(file);
            trajectories.check(t, file.toString());
            java.io.ByteArrayOutputStream now = new java.io.ByteArrayOutputStream(old.length + 64);
            trajectories.write(t, now, file.toString());
            if (now.size() != old.length || !java.util.Arrays.equals(now.toByteArray(), old)) {
                return false;
            }
        }
        return true;
    }

    private static void writeNewFile(Path file, AtomicFiles.Content content, boolean force) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE)) {
            OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), 1 << 16);
            content.writeTo(out);
            out.flush();
            if (force) {
                ch.force(true);
            }
        } catch (FileAlreadyExistsException e) {
            throw new StorageException(file, "already exists", e);
        } catch (NoSuchFileException e) {
            throw new StorageException(file, "folder vanished while writing", e);
        }
    }

    private static void createFolder(Path dir) throws IOException {
        try {
            Files.createDirectory(dir);
        } catch (FileAlreadyExistsException e) {
            throw new StorageException(dir, "already exists", e);
        } catch (IOException e) {
            throw new StorageException(dir, "cannot create folder: " + e, e);
        }
    }

    /** Creates {@code dir} and missing parents, forcing each parent that got a new entry. */
    public static void createDurably(Path dir) throws IOException {
        Path abs = dir.toAbsolutePath();
        if (Files.isDirectory(abs)) {
            return;
        }
        if (Files.exists(abs, LinkOption.NOFOLLOW_LINKS)) {
            throw new StorageException(abs, "is not a folder");
        }
        createDurably(abs.getParent());
        try {
            Files.createDirectory(abs);
        } catch (FileAlreadyExistsException e) {
            if (!Files.isDirectory(abs)) {
                throw new StorageException(abs, "is not a folder", e);
            }
            return;
        } catch (IOException e) {
            throw new StorageException(abs, "cannot create folder: " + e, e);
        }
        AtomicFiles.forceFolder(abs.getParent());
    }

    static List<Path> list(Path dir) throws IOException {
        List<Path> out = new ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir)) {
            for (Path p : ds) {
                out.add(p);
            }
        } catch (NoSuchFileException e) {
            throw new StorageException(dir, "folder does not exist", e);
        }
        out.sort(null);
        return out;
    }

    private static void deleteQuietly(Path p) {
        try {
            AtomicFiles.deleteTree(p);
        } catch (IOException ignored) {
            // a hidden leftover is removed by the next writer's recovery
        }
    }

    // ------------------------------------------------------------------ names

    /** The folder names of a space's sets, checked before anything is written. */
    private record Names(Map<String, String> sets) {
    }

    private static Names names(ApplicationSpace space, Path folder) throws StorageException {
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
        for (Kind<?> k : kinds(space)) {
            for (String name : k.objects.keySet()) {
                try {
                    SpaceLayout.objectFile(name);
                } catch (IllegalArgumentException e) {
                    throw new StorageException(folder.resolve(k.folder), "cannot store '" + name + "': " + e.getMessage(), e);
                }
            }
        }
        return new Names(sets);
    }

    private static String setFolderName(String setID, Path spaceFolder) throws StorageException {
        try {
            return SpaceLayout.setFolder(setID);
        } catch (IllegalArgumentException e) {
            throw new StorageException(spaceFolder, "TrajectorySet: " + e.getMessage(), e);
        }
    }

    private static void checkTrajectoryNames(TrajectorySet s, Path setFolder) throws StorageException {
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
