package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;

/**
 * What every control module of the Learning Control (spec 3.1) offers remotely: its ID, whether
 * it runs, and a way to look at what it did.
 */
public interface ControlModule extends Remote {

    /** The module's ID. */
    String getID() throws RemoteException;

    /** Whether the module is observing (it is from construction until stopModule). */
    boolean isRunning() throws RemoteException;

    /**
     * How many times the module invoked the module it controls (partitionings, extractions,
     * characterisations, transfers, stored TrajectorySets) since it started.
     */
    long getNumberOfInvocations() throws RemoteException;

    /** The message of the last failure the module met while observing or invoking, or null. */
    String getLastError() throws RemoteException;
}
