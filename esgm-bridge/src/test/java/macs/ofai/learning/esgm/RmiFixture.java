package macs.ofai.learning.esgm;

import java.nio.file.Path;
import java.rmi.NoSuchObjectException;
import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.Map;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.tools.ParameterProvider;

/**
 * The real ApplicationSpacesModule (learning-modules), new and empty, persisting every
 * TrajectorySet into a folder, exported over RMI on loopback and bound in a registry of its own
 * on a free port; it can be taken down and brought up again.
 */
final class RmiFixture implements AutoCloseable {
    static final String ID = "ApplicationSpacesModule";

    final int port;
    final Registry registry;
    final ApplicationSpacesModule asm;
    final Path location;
    private boolean exported;

    RmiFixture(Path location) throws Exception {
        this.location = location;
        this.asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "esgm-test",
                "ModuleLocationWriter", location.toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"), ID));
        this.port = EsgmSimulator.freePort("127.0.0.1");
        this.registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        bringUp();
    }

    /** The module's URL, //127.0.0.1:port/ApplicationSpacesModule. */
    String url() {
        return "//127.0.0.1:" + port + "/" + ID;
    }

    /** Exports and binds the module. */
    synchronized void bringUp() throws Exception {
        Remote stub = RmiEndpoints.export(asm, "127.0.0.1");
        exported = true;
        registry.rebind(ID, stub);
    }

    /** Unbinds and unexports the module: calls on old stubs fail, lookups find nothing. */
    synchronized void takeDown() throws Exception {
        registry.unbind(ID);
        UnicastRemoteObject.unexportObject(asm, true);
        exported = false;
    }

    /** The space as the module holds it now. */
    ApplicationSpace space(String id) {
        return asm.getApplicationSpace(id);
    }

    /** The space as read back from what the module persisted. */
    ApplicationSpace persistedSpace(String id) {
        try (ApplicationSpacesModule reread = new ApplicationSpacesModule(ParameterProvider.of(Map.of(
                "ModuleLocationReader", location.toString(), "MediatypeReader", "filesystem",
                "ApplicationSpacesModuleReaderPackage", "DEFAULT"), "reread"))) {
            return reread.getApplicationSpace(id);
        }
    }

    @Override
    public synchronized void close() throws java.rmi.RemoteException {
        try {
            registry.unbind(ID);
        } catch (Exception ignored) {
            // already gone
        }
        if (exported) {
            try {
                UnicastRemoteObject.unexportObject(asm, true);
            } catch (NoSuchObjectException ignored) {
                // not exported
            }
        }
        asm.close();
        UnicastRemoteObject.unexportObject(registry, true);
    }
}
