package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;
import java.util.Set;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A module that stores ApplicationSpaces, the data the learning uses (spec 3.1, 2.2.4). Everything
 * crosses by value: what a caller gets is a copy; changes reach the module only through the
 * {@code add…} methods.
 *
 * <p>Durability: when {@link #addTrajectorySet} and the other {@code add…} methods return, what they
 * added is persisted (acknowledged = persisted) where the module was configured with a writer; a
 * process killed afterwards loses none of it.
 */
public interface ApplicationSpacesModuleInterface extends Remote {

    /** The ID of the stored ApplicationSpacesModule (e.g. "demo"). */
    String getID() throws RemoteException;

    /**
     * Adds {@code set} to the ApplicationSpace {@code applicationSpaceID}, creating the space where
     * there is none; a set of the same ID is replaced. Durable when it returns.
     *
     * @throws IllegalArgumentException if the ID is blank or the set is null (RMI hands a module's
     *         unchecked exceptions to the caller as themselves)
     * @throws RemoteException if the call failed; a {@link NotStoredException} (over RMI inside a
     *         {@link java.rmi.ServerException}: {@link NotStoredException#in}) where the set could not
     *         be persisted (then it is not added either, and the module serves on)
     */
    void addTrajectorySet(String applicationSpaceID, TrajectorySet set) throws RemoteException;

    /** The IDs of the stored ApplicationSpaces, in order. */
    Set<String> getApplicationSpaceIDs() throws RemoteException;

    /** A copy of the ApplicationSpace {@code applicationSpaceID}, or null where there is none. */
    ApplicationSpace getApplicationSpace(String applicationSpaceID) throws RemoteException;

    /**
     * The space's revision: a number that grows with every TrajectorySet and every derived object
     * stored into it (beside the spec's interface: the narrow calls of DESIGN 9); -1 where there is
     * no such space.
     */
    long getRevision(String applicationSpaceID) throws RemoteException;

    /**
     * The TrajectorySets added or replaced after {@code revision} (every one for a revision below 0),
     * the space's revision now and the IDs of all its sets: what a copy of the space needs to catch
     * up, without the sets it has (beside the spec's interface); null where there is no such space.
     */
    SetsSince getTrajectorySetsSince(String applicationSpaceID, long revision) throws RemoteException;

    /**
     * The space's Partitioners, ChannelExtractors and EventCharacterisers and its set IDs, without a
     * trajectory (beside the spec's interface); null where there is no such space.
     */
    DerivedObjects getDerivedObjects(String applicationSpaceID) throws RemoteException;

    /** The number of TrajectorySets in the space (0 where there is no such space). */
    int getNumberOfTrajectorySets(String applicationSpaceID) throws RemoteException;

    /** The IDs of the space's TrajectorySets, in order (empty where there is no such space). */
    Set<String> getTrajectorySetIDs(String applicationSpaceID) throws RemoteException;

    /** A copy of one TrajectorySet, or null. */
    TrajectorySet getTrajectorySet(String applicationSpaceID, String trajectorySetID) throws RemoteException;

    /**
     * Stores {@code partitioner} in the space under {@code name} (usually the ID of the module that
     * made it), replacing one of that name. Durable when it returns.
     *
     * @throws IllegalArgumentException if there is no such space
     */
    void addPartitioner(String applicationSpaceID, String name, Partitioner partitioner) throws RemoteException;

    /** Stores a ChannelExtractor, as {@link #addPartitioner}. */
    void addChannelExtractor(String applicationSpaceID, String name, ChannelExtractor extractor)
            throws RemoteException;

    /** Stores an EventCharacteriser, as {@link #addPartitioner}. */
    void addEventCharacteriser(String applicationSpaceID, String name, EventCharacteriser characteriser)
            throws RemoteException;

    /** A copy of the named Partitioner of the space, or null. */
    Partitioner getPartitioner(String applicationSpaceID, String name) throws RemoteException;

    /** A copy of the named ChannelExtractor of the space, or null. */
    ChannelExtractor getChannelExtractor(String applicationSpaceID, String name) throws RemoteException;

    /** A copy of the named EventCharacteriser of the space, or null. */
    EventCharacteriser getEventCharacteriser(String applicationSpaceID, String name) throws RemoteException;

    /**
     * What the space holds and how often each part changed, so that control modules can observe
     * it cheaply (spec 3.1: PartitioningControlModule and the others); null where there is no such space.
     */
    ApplicationSpaceStatus getStatus(String applicationSpaceID) throws RemoteException;

    /**
     * Writes the whole module to its ModuleLocationWriter now (what {@code stopModule} also does).
     *
     * @throws IllegalStateException if the module was configured without a writer
     */
    void save() throws RemoteException;
}
