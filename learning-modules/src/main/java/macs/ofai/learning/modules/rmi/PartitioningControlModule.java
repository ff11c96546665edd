package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;
import java.util.Set;

/**
 * A module that observes an {@link ApplicationSpacesModuleInterface} and invokes
 * {@link PartitioningModuleInterface#partition} when one of its ApplicationSpaces has changed
 * significantly since its last partitioning (spec 3.1, 3.3.3).
 */
public interface PartitioningControlModule extends ControlModule {

    /**
     * Checks every space now, as the periodic check does, and partitions those that need it.
     *
     * @return the IDs of the spaces partitioned by this check
     */
    Set<String> checkNow() throws RemoteException;

    /** How many times space {@code applicationSpaceID} was partitioned by this module. */
    long getNumberOfPartitionings(String applicationSpaceID) throws RemoteException;
}
