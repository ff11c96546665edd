package macs.ofai.learning.modules.it;

import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.ObjectOutputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.rmi.Remote;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A hand-made JRMP client, as a hostile peer writes one: it opens a connection to an exported
 * object, sends a call header and as many bytes of the call's arguments as it likes, and may then
 * fall silent (Java RMI's wire protocol: "JRMI", version 2, stream protocol; the server's
 * endpoint; the client's; a Call message: ObjID, operation -1, method hash, arguments in an
 * object stream whose class descriptors carry a codebase annotation).
 */
final class Jrmp {
    private Jrmp() {
    }

    /** Where an exported object listens and its object ID as written on the wire (22 bytes). */
    record Target(String host, int port, byte[] objID) {
        /** The target of {@code stub}, read from its description (endpoint and ObjID). */
        static Target of(Remote stub) {
            String s = stub.toString();
            Matcher e = Pattern.compile("endpoint:\\[([^:\\]]+):(\\d+)").matcher(s);
            Matcher o = Pattern.compile("objID:\\[([0-9a-f-]+):([0-9a-f-]+):([0-9a-f-]+), (-?\\d+)\\]").matcher(s);
            if (!e.find() || !o.find()) {
                throw new IllegalArgumentException("cannot read the endpoint of " + s);
            }
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            try (DataOutputStream d = new DataOutputStream(b)) {
                d.writeLong(Long.parseLong(o.group(4)));                 // objNum
                d.writeInt(Integer.parseUnsignedInt(o.group(1).replace("-", ""), 16) * (o.group(1).startsWith("-") ? -1 : 1));
                d.writeLong(Long.parseLong(o.group(2), 16));              // UID time
                d.writeShort(Short.parseShort(o.group(3), 16));           // UID count
            } catch (IOException x) {
                throw new AssertionError(x);
            }
            return new Target(e.group(1), Integer.parseInt(e.group(2)), b.toByteArray());
        }
    }

    /** An object stream as RMI's MarshalOutputStream writes it: a (null) codebase after each class. */
    static final class Marshal extends ObjectOutputStream {
        Marshal(OutputStream out) throws IOException {
            super(out);
        }

        @Override
        protected void annotateClass(Class<?> cl) throws IOException {
            writeObject(null);
        }

        @Override
        protected void annotateProxyClass(Class<?> cl) throws IOException {
            writeObject(null);
        }
    }

    /** What {@code args} look like on the wire after the call header (the object stream's bytes). */
    static byte[] call(Target t, long methodHash, Object... args) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (Marshal m = new Marshal(b)) {
            m.write(t.objID());
            m.writeInt(-1);
            m.writeLong(methodHash);
            for (Object a : args) {
                m.writeObject(a);
            }
        }
        return b.toByteArray();
    }

    /**
     * Connects, performs the handshake and sends the Call message byte and the first
     * {@code length} bytes of {@code call}; returns the open socket and how many bytes went out.
     */
    static Sent send(Target t, byte[] call, int length) throws IOException {
        Socket s = new Socket();
        s.connect(new InetSocketAddress(t.host(), t.port()), 5000);
        DataOutputStream out = new DataOutputStream(s.getOutputStream());
        out.writeInt(0x4a524d49);   // "JRMI"
        out.writeShort(2);          // version
        out.writeByte(0x4b);        // StreamProtocol
        out.flush();
        DataInputStream in = new DataInputStream(s.getInputStream());
        if (in.readByte() != 0x4e) {
            throw new IOException("no ProtocolAck");
        }
        in.readUTF();
        in.readInt();
        ByteArrayOutputStream head = new ByteArrayOutputStream();
        DataOutputStream h = new DataOutputStream(head);
        h.writeUTF("127.0.0.1");
        h.writeInt(0);
        h.writeByte(0x50);          // Call
        out.write(head.toByteArray());
        out.write(call, 0, length);
        out.flush();
        return new Sent(s, 7 + head.size() + length);
    }

    /** An open attacking connection and the bytes it sent. */
    record Sent(Socket socket, int bytes) implements AutoCloseable {
        @Override
        public void close() throws IOException {
            socket.close();
        }
    }

    /** The offset just after the first array header (TC_ARRAY, class, length) in {@code stream}. */
    static int afterFirstArrayLength(byte[] stream, int length) {
        byte[] len = {(byte) (length >>> 24), (byte) (length >>> 16), (byte) (length >>> 8), (byte) length};
        for (int i = 0; i + 4 <= stream.length; i++) {
            if (stream[i] == len[0] && stream[i + 1] == len[1] && stream[i + 2] == len[2] && stream[i + 3] == len[3]) {
                return i + 4;
            }
        }
        throw new IllegalArgumentException("no array of " + length + " elements in the stream");
    }

    /**
     * The SerialDOS payload: nested HashSets of depth {@code depth}, two per level, whose hashCode
     * on deserialisation takes time doubling with every level.
     */
    static java.util.Set<Object> serialDos(int depth) {
        java.util.Set<Object> root = new java.util.HashSet<>();
        java.util.Set<Object> s1 = root;
        java.util.Set<Object> s2 = new java.util.HashSet<>();
        for (int i = 0; i < depth; i++) {
            java.util.Set<Object> t1 = new java.util.HashSet<>();
            java.util.Set<Object> t2 = new java.util.HashSet<>();
            t1.add("foo");
            s1.add(t1);
            s1.add(t2);
            s2.add(t1);
            s2.add(t2);
            s1 = t1;
            s2 = t2;
        }
        return root;
    }
}
