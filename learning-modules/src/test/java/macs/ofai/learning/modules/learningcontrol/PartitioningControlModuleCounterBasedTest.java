package macs.ofai.learning.modules.learningcontrol;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.rmi.Remote;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.it.ModuleProcesses;
import macs.ofai.learning.modules.it.TestSets;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/**
 * Spec 3.3.3 over real RMI in one JVM: partitioning when Threshold new sets arrived (by ID, a
 * replaced set is not new), per space, counting from the last partitioning.
 */
class PartitioningControlModuleCounterBasedTest {

    private Registry registry;
    private ApplicationSpacesModule asm;
    private PartitioningModule pm;
    private PartitioningControlModuleCounterBased control;
    private ApplicationSpacesModuleInterface stub;

    @BeforeEach
    void start() throws Exception {
        int port = ModuleProcesses.freePort();
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "x"), "ApplicationSpacesModule"));
        pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", "macs.ofai.learning.partitioning.GraphPartitioner"), "GraphPartitioner"));
        bind("ApplicationSpacesModule", asm);
        bind("GraphPartitioner", pm);
        // an interval far longer than the test: only checkNow() checks
        control = new PartitioningControlModuleCounterBased(ParameterProvider.of(Map.of("Threshold", "3",
                "UpdateInterval", "3600", "ApplicationSpacesModuleInterface", "//127.0.0.1:" + port + "/ApplicationSpacesModule",
                "PartitioningModuleInterface", "//127.0.0.1:" + port + "/GraphPartitioner"), "PartitioningControlModule"));
        stub = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
    }

    private void bind(String id, Remote r) throws Exception {
        registry.rebind(id, RmiEndpoints.export(r, "127.0.0.1"));
    }

    @AfterEach
    void stop() throws Exception {
        control.close();
        UnicastRemoteObject.unexportObject(asm, true);
        UnicastRemoteObject.unexportObject(pm, true);
        UnicastRemoteObject.unexportObject(registry, true);
    }

    @Test
    void partitionsAtTheThresholdCountingNewIDsOnly() throws Exception {
        stub.addTrajectorySet("lift", TestSets.of("a", 2, 20));
        stub.addTrajectorySet("lift", TestSets.of("b", 2, 20));
        stub.addTrajectorySet("lift", TestSets.of("b", 2, 20)); // replaced: still two new
        stub.addTrajectorySet("push", TestSets.of("p", 2, 20));
        assertEquals(Set.of(), control.checkNow());
        assertNull(stub.getPartitioner("lift", "GraphPartitioner"));
        stub.addTrajectorySet("lift", TestSets.of("c", 2, 20));
        assertEquals(Set.of("lift"), control.checkNow());
        assertNotNull(stub.getPartitioner("lift", "GraphPartitioner"));
        assertEquals(Set.of(), control.checkNow(), "nothing new since");
        stub.addTrajectorySet("lift", TestSets.of("d", 2, 20));
        stub.addTrajectorySet("lift", TestSets.of("e", 2, 20));
        assertEquals(Set.of(), control.checkNow());
        stub.addTrajectorySet("lift", TestSets.of("f", 2, 20));
        stub.addTrajectorySet("push", TestSets.of("q", 2, 20));
        stub.addTrajectorySet("push", TestSets.of("r", 2, 20));
        assertEquals(Set.of("lift", "push"), control.checkNow());
        assertEquals(2, control.getNumberOfPartitionings("lift"));
        assertEquals(1, control.getNumberOfPartitionings("push"));
        assertEquals(3, control.getNumberOfInvocations());
        assertNull(control.getLastError());
        assertEquals(2L, stub.getStatus("lift").partitioners().get("GraphPartitioner"));
    }

    @Test
    void aMissingPartitioningModuleIsRecordedAndRetried() throws Exception {
        registry.unbind("GraphPartitioner");
        for (String id : new String[] {"a", "b", "c"}) {
            stub.addTrajectorySet("lift", TestSets.of(id, 2, 20));
        }
        assertEquals(Set.of(), control.checkNow());
        assertNotNull(control.getLastError());
        registry.rebind("GraphPartitioner", java.rmi.server.RemoteObject.toStub(pm)); // back again
        assertEquals(Set.of("lift"), control.checkNow(), "looked up again after the failure");
    }

    @Test
    void badParametersAreNamed() {
        ParameterException e = org.junit.jupiter.api.Assertions.assertThrows(ParameterException.class,
                () -> new PartitioningControlModuleCounterBased(ParameterProvider.of(Map.of("Threshold", "0",
                        "UpdateInterval", "1", "ApplicationSpacesModuleInterface", "//h/A",
                        "PartitioningModuleInterface", "//h/P"))));
        assertEquals("Threshold", e.getParameter());
    }
}
