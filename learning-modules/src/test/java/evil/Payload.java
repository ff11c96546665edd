package evil;

import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.io.Serializable;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A serialisable class outside the project's and the JDK's packages whose deserialisation leaves a
 * trace: reading it back writes the file it names. Sent to the learning architecture's RMI
 * endpoints, it must be rejected before it is ever instantiated. It is a Remote so that the
 * registry's own built-in filter (which admits Remotes) does not reject it first.
 */
public class Payload implements java.rmi.Remote, Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    private final String marker;

    public Payload(Path marker) {
        this.marker = marker.toString();
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        Files.writeString(Path.of(marker), "instantiated in " + ProcessHandle.current().pid());
    }
}
