package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;

/**
 * A module that monitors the agent's perception with respect to its own actions (spec 3.1, 4.1):
 * while a behaviour is applied it records the trajectories of the pre-, during- and
 * post-application phases and stores each TrajectorySet into the ApplicationSpace of that
 * behaviour through an {@link ApplicationSpacesModuleInterface}. How the phases are cut is up to
 * the implementation.
 *
 * <p>{@link #getNumberOfInvocations()} counts the TrajectorySets stored (acknowledged by the
 * ApplicationSpacesModule).
 */
public interface BehaviourMonitoringModule extends ControlModule {

    /** Starts monitoring (a module monitors from construction unless configured otherwise). */
    void startMonitoring() throws RemoteException;

    /** Stops monitoring; a TrajectorySet being recorded is dropped, not stored half. */
    void stopMonitoring() throws RemoteException;

    /** Whether the module is monitoring now. */
    boolean isMonitoring() throws RemoteException;
}
