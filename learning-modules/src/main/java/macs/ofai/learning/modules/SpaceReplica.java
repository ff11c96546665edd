package macs.ofai.learning.modules;

import java.rmi.RemoteException;
import java.util.HashSet;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.DerivedObjects;
import macs.ofai.learning.modules.rmi.SetsSince;

/**
 * A learning module's own copy of one ApplicationSpace, brought up to date with the narrow calls
 * (DESIGN 9): the TrajectorySets added since the copy's revision and the derived objects without
 * trajectories, so that a learning round ships what changed, not the whole space. Where the
 * serving module restarted (another epoch) or the copy's sets are not the space's, it is made
 * again from every set. Not thread-safe: a module refreshes it under its own lock.
 */
public final class SpaceReplica {
    private final String spaceID;
    private ApplicationSpace sets;
    private long epoch;
    private long revision = -1;
    private long shipped;

    public SpaceReplica(String spaceID) {
        this.spaceID = spaceID;
    }

    /**
     * The space as {@code asm} holds it now: its sets (those this copy lacks fetched), and its
     * derived objects.
     *
     * @throws IllegalArgumentException where the module holds no such space
     */
    public ApplicationSpace refresh(ApplicationSpacesModuleInterface asm) throws RemoteException {
        return refresh(asm, true);
    }

    /**
     * The space as {@code asm} holds it now, with its derived objects only where {@code derived}
     * (a partitioning needs the sets alone).
     *
     * @throws IllegalArgumentException where the module holds no such space
     */
    public ApplicationSpace refresh(ApplicationSpacesModuleInterface asm, boolean derived) throws RemoteException {
        SetsSince since = asm.getTrajectorySetsSince(spaceID, revision);
        if (since == null) {
            throw new IllegalArgumentException("ApplicationSpacesModule '" + asm.getID() + "' has no ApplicationSpace '"
                    + spaceID + "'");
        }
        if (sets != null && since.epoch() != epoch) {
            since = asm.getTrajectorySetsSince(spaceID, -1); // the module restarted: make the copy again
            sets = null;
        }
        apply(since);
        if (!sets.getTrajectorySetIDs().equals(since.trajectorySetIDs())) {
            sets = null;
            apply(asm.getTrajectorySetsSince(spaceID, -1));
        }
        DerivedObjects learned = derived ? asm.getDerivedObjects(spaceID) : null;
        ApplicationSpace out = new ApplicationSpace(spaceID);
        for (TrajectorySet s : sets.getTrajectorySets()) {
            if (learned == null || learned.trajectorySetIDs().contains(s.getID())) {
                out.addTrajectorySet(s);
            }
        }
        if (learned != null) {
            learned.into(out);
        }
        return out;
    }

    private void apply(SetsSince since) {
        if (sets == null) {
            sets = new ApplicationSpace(spaceID);
        }
        for (TrajectorySet s : since.sets()) {
            sets.addTrajectorySet(s);
        }
        Set<String> gone = new HashSet<>(sets.getTrajectorySetIDs());
        gone.removeAll(since.trajectorySetIDs());
        if (!gone.isEmpty()) {
            ApplicationSpace kept = new ApplicationSpace(spaceID);
            for (TrajectorySet s : sets.getTrajectorySets()) {
                if (!gone.contains(s.getID())) {
                    kept.addTrajectorySet(s);
                }
            }
            sets = kept;
        }
        shipped += since.sets().size();
        epoch = since.epoch();
        revision = since.revision();
    }

    /** The revision the copy is at (-1 before the first refresh). */
    public long revision() {
        return revision;
    }

    /** How many TrajectorySets were fetched for this copy in all. */
    public long setsFetched() {
        return shipped;
    }
}
