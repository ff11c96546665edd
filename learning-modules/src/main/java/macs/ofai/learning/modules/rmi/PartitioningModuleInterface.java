package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;

import macs.ofai.learning.data.Part;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A module that creates or updates the Partitioner of an ApplicationSpace (spec 3.1, 3.3.2).
 */
public interface PartitioningModuleInterface extends Remote {

    /** The module's ID; the Partitioner it makes is stored in the space under this name. */
    String getID() throws RemoteException;

    /** The part of the trajectories this module's Partitioner works on (config parameter Part). */
    Part getPart() throws RemoteException;

    /**
     * Requests the ApplicationSpace {@code applicationSpaceID} from {@code appModule}, learns a
     * Partitioner of the configured class on it and stores it back into {@code appModule} under
     * {@link #getID()}.
     *
     * @return the new Partitioner (a copy)
     * @throws IllegalArgumentException if {@code appModule} has no such space
     * @throws RemoteException          if talking to {@code appModule} failed
     */
    Partitioner partition(ApplicationSpacesModuleInterface appModule, String applicationSpaceID)
            throws RemoteException;
}
