package macs.ofai.learning.modules.learningcontrol;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.time.Duration;
import java.util.Map;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.it.ModuleProcesses;
import macs.ofai.learning.modules.it.TestSets;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/**
 * The pipeline keeps learning other spaces while one space's partitioning takes long (issue 10: a
 * client-sent set kept the partitioning busy for minutes, so nothing else got learned). Real RMI in
 * one JVM; the long partitioning is a {@link BlockingPartitioner} that waits until released.
 */
class BusySpaceTest {
    private Registry registry;
    private ApplicationSpacesModule asm;
    private PartitioningModule pm;
    private PartitioningControlModuleCounterBased control;
    private ApplicationSpacesModuleInterface stub;

    @BeforeEach
    void start() throws Exception {
        BlockingPartitioner.reset();
        int port = ModuleProcesses.freePort();
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "x"), "ApplicationSpacesModule"));
        pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", BlockingPartitioner.class.getName()), "Blocking"));
        registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
        registry.rebind("Blocking", RmiEndpoints.export(pm, "127.0.0.1"));
        control = new PartitioningControlModuleCounterBased(ParameterProvider.of(Map.of("Threshold", "1",
                "UpdateInterval", "0.2", "ApplicationSpacesModuleInterface", "//127.0.0.1:" + port + "/ApplicationSpacesModule",
                "PartitioningModuleInterface", "//127.0.0.1:" + port + "/Blocking"), "PartitioningControlModule"));
        stub = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    @AfterEach
    void stop() throws Exception {
        BlockingPartitioner.release();
        control.close();
        for (Remote r : new Remote[] {asm, pm, registry}) {
            UnicastRemoteObject.unexportObject(r, true);
        }
    }

    @Test
    void anotherSpaceIsPartitionedWhileOneIsBusy() throws Exception {
        stub.addTrajectorySet("slow space", TestSets.of("s1", 2, 20));
        ModuleProcesses.await("the slow partitioning to begin", Duration.ofSeconds(20),
                () -> BlockingPartitioner.started("slow space"));
        stub.addTrajectorySet("fast space", TestSets.of("f1", 2, 20));
        ModuleProcesses.await("'fast space' to be partitioned while 'slow space' still is", Duration.ofSeconds(20), () -> {
            try {
                return stub.getPartitioner("fast space", "Blocking") != null;
            } catch (java.rmi.RemoteException e) {
                throw new AssertionError(e);
            }
        });
        assertNull(stub.getPartitioner("slow space", "Blocking"), "the slow one is still at work");
        assertTrue(control.isBusy("slow space"));
        ModuleProcesses.await("'fast space' done", Duration.ofSeconds(20), () -> !control.isBusy("fast space"));
        // a second set for the busy space waits for it; nothing starts twice
        stub.addTrajectorySet("slow space", TestSets.of("s2", 2, 20));
        Thread.sleep(600);
        assertTrue(control.isBusy("slow space"));
        BlockingPartitioner.release();
        ModuleProcesses.await("'slow space' to be partitioned once released", Duration.ofSeconds(20), () -> {
            try {
                return stub.getPartitioner("slow space", "Blocking") != null;
            } catch (java.rmi.RemoteException e) {
                throw new AssertionError(e);
            }
        });
        assertNotNull(stub.getPartitioner("fast space", "Blocking"));
        assertNull(control.getLastError(), control.getLastError());
    }
}
