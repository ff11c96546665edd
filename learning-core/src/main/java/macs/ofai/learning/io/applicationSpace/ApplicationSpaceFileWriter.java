package macs.ofai.learning.io.applicationSpace;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Objects;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.FolderLocks;
import macs.ofai.learning.io.internal.GroupCommit;
import macs.ofai.learning.io.internal.SetFolderWriter;
import macs.ofai.learning.io.internal.SpaceTransaction;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Writes an ApplicationSpace into a folder (spec 2.3): a folder per TrajectorySet holding a folder
 * per GenericTrajectory with its {@code trajectory.xml}, and the derived objects as
 * {@code partitioners/<name>.xml}, {@code channelExtractors/<name>.xml},
 * {@code eventCharacterisers/<name>.xml}. The layout, the names and the crash-safety protocol are
 * described in the {@linkplain macs.ofai.learning.io.applicationSpace package description}.
 *
 * <p>{@link #write(ApplicationSpace, Path)} mirrors the space: afterwards the folder holds exactly
 * its sets and objects. It is one transaction: every new or changed set folder and object file is
 * first written beside the old ones under hidden names and made durable, and only then renamed
 * into place; on a failure before that, the staged content is removed and the stored data is
 * untouched. A set whose stored files already are what would be written is left as it is, so
 * rewriting a large, mostly unchanged space costs reading, not writing and forcing.
 * {@link #writeTrajectorySet} stores one set as it arrives and returns only once it is durable;
 * concurrent calls share their forces (group commit).
 *
 * <p>A trajectory read from a stored file and unchanged since is not written again: its file is
 * hard-linked from where it was read (see {@code io.internal.SetFolderWriter}); this is safe
 * because no writer of this program ever changes a stored file in place — files are only ever
 * replaced by renaming a new file (a new inode) over them.
 *
 * <p>Every ID is checked to have a folder name before anything is written, and every trajectory
 * written to read back ({@link GenericTrajectoryXMLFileWriter#check}). Thread-safe: in this process
 * a mirror or a removal waits for every other write of the same folder, while single-set writes
 * run together. One process at a time may write a given folder.
 */
public final class ApplicationSpaceFileWriter implements ApplicationSpaceWriter {
    private final SetFolderWriter sets;
    private final boolean durable;
    private final GroupCommit commits = new GroupCommit();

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
        this.sets = new SetFolderWriter(Objects.requireNonNull(trajectories, "trajectories"));
        this.durable = durable;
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
        Objects.requireNonNull(space, "ApplicationSpace");
        try (FolderLocks.Held held = FolderLocks.exclusive(folder)) {
            SpaceTransaction tx = SpaceTransaction.stage(sets, space, folder, durable);
            try {
                tx.commit();
            } catch (IOException | RuntimeException e) {
                tx.abort();
                throw e;
            }
        }
    }

    /**
     * Stores one TrajectorySet into the ApplicationSpace folder {@code spaceFolder} (created where
     * missing), replacing a stored set of the same ID, and returns once it is durable: the set is
     * written complete into a hidden folder, forced to the device together with the sets other
     * threads store meanwhile, renamed into place atomically, and the space folder forced. A crash
     * at any moment leaves the set absent, or its previous version, or the new one — each
     * complete. Other sets and derived objects are not touched.
     *
     * @throws StorageException naming the ID, file or folder that could not be stored; then what
     *                          was stored is untouched
     */
    public void writeTrajectorySet(TrajectorySet set, Path spaceFolder) throws IOException {
        Objects.requireNonNull(set, "TrajectorySet");
        try (FolderLocks.Held held = FolderLocks.shared(spaceFolder)) {
            SpaceTransaction.storeSet(sets, commits, set, spaceFolder);
        }
    }

    /**
     * Removes the stored TrajectorySet {@code setID} from {@code spaceFolder}, durably; the folder
     * disappears in one step (renamed to a hidden name, then deleted).
     *
     * @return whether it was stored
     * @throws StorageException naming the folder that could not be removed
     */
    public boolean removeTrajectorySet(String setID, Path spaceFolder) throws IOException {
        try (FolderLocks.Held held = FolderLocks.exclusive(spaceFolder)) {
            return SpaceTransaction.removeSet(setID, spaceFolder);
        }
    }

    /**
     * Completes or undoes what a killed writer left in {@code spaceFolder}: a set renamed aside
     * whose replacement never arrived is put back; staged, removed and temporary leftovers are
     * deleted. Only for a folder no writer of this process is writing.
     *
     * @throws StorageException naming what could not be put back or deleted
     */
    public static void recover(Path spaceFolder) throws IOException {
        try (FolderLocks.Held held = FolderLocks.exclusive(spaceFolder)) {
            SpaceTransaction.recover(spaceFolder);
        }
    }
}
