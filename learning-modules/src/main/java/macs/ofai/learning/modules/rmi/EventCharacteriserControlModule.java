package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;
import java.util.Set;

/**
 * A module that observes the ChannelExtractors of the ApplicationSpaces in an
 * {@link ApplicationSpacesModuleInterface} and invokes an {@link EventCharacterisationModuleInterface}
 * when there are new channels to describe (spec 3.1).
 */
public interface EventCharacteriserControlModule extends ControlModule {

    /** Checks now; @return the IDs of the spaces characterised by this check. */
    Set<String> checkNow() throws RemoteException;
}
